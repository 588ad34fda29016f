// The two static models: pressure sum (Eq 4.16, H.5) and back pressure (Eq 4.17, H.6).
#include <cmath>

#include "controller/measure/le_estimator.hpp"

namespace stc::control {

PolynomialEstimator::PolynomialEstimator(std::string name, const MeasureConfig& c, const PolynomialParams& p,
                                         Input input)
    : cfg_(c), p_(p), input_(input), screen_(c.screen), name_(std::move(name)) {
  validate(c);
  validate(p);
  reset();
}

void PolynomialEstimator::reset() {
  screen_.reset();
  last_good_.fill(Sample::kMissing);
  u_ = 0.0;
  reset_output(cfg_.edges.no_crossing_in);
}

double PolynomialEstimator::update(const Sample& s) {
  const StationMask failed = screen_.update(s.p_psia);
  for (std::size_t i = 0; i < kStations; ++i)
    if (!has_station(failed, i)) last_good_[i] = s.p_psia[i];
  double u = 0.0;
  StationMask excluded = 0;
  if (input_ == Input::pressure_sum) {
    excluded = failed;
    for (std::size_t i = 0; i < kStations; ++i) u += last_good_[i];  // NaN while a station never read well
  } else {
    const std::size_t b = cfg_.stations.back_pressure_station;
    excluded = static_cast<StationMask>(failed & (1u << b));
    u = last_good_[b];
  }
  const std::uint32_t fl = excluded ? kLeStationExcluded : kLeOk;
  if (std::isnan(u)) return hold(fl | kLeTooFewStations, excluded);
  u_ = u;
  // Horner, highest power first.
  double x = p_.c[p_.degree];
  for (std::size_t k = p_.degree; k-- > 0;) x = x * u + p_.c[k];
  return finish(x, fl, excluded);
}

}  // namespace stc::control
