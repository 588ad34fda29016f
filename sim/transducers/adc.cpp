// The ADC of sim/transducers/adc.hpp: its parameters checked at construction, counts() rounding by floor(x + ½) and
// clipping at the end codes, NaN volts mapped to kNoCounts and back.
#include "sim/transducers/adc.hpp"

#include <cmath>
#include <string>

#include "core/error.hpp"

namespace stc::sim {
namespace {

const AdcParams& checked(const AdcParams& p) {
  if (p.bits < 2 || p.bits > 24)
    throw InputError("bits", std::to_string(p.bits) + " is out of range; expected 2 <= bits <= 24");
  if (!(std::isfinite(p.v_min_volts) && std::isfinite(p.v_max_volts) && p.v_min_volts < p.v_max_volts))
    throw InputError("v_max_volts", std::to_string(p.v_max_volts) +
                                        " is out of range; expected finite v_min_volts < v_max_volts");
  return p;
}

}  // namespace

Adc::Adc(const AdcParams& params)
    : params_(checked(params)),
      mid_(0.5 * (params.v_min_volts + params.v_max_volts)),
      lsb_((params.v_max_volts - params.v_min_volts) / std::ldexp(1.0, params.bits)),
      lo_(-(std::int32_t{1} << (params.bits - 1))),
      hi_((std::int32_t{1} << (params.bits - 1)) - 1) {}

std::int32_t Adc::counts(double volts) const {
  if (std::isnan(volts)) return kNoCounts;
  const double n = std::floor((volts - mid_) / lsb_ + 0.5);
  if (n <= static_cast<double>(lo_)) return lo_;
  if (n >= static_cast<double>(hi_)) return hi_;
  return static_cast<std::int32_t>(n);
}

double Adc::volts(std::int32_t counts) const {
  if (counts == kNoCounts) return std::numeric_limits<double>::quiet_NaN();
  return mid_ + static_cast<double>(counts) * lsb_;
}

}  // namespace stc::sim
