#pragma once
// The analog-to-digital converter: an ideal bipolar b-bit quantiser over [v_min, v_max] (NI PXI-6259: 16 bit,
// ±10 V). Code n stands for v_mid + n·LSB, LSB = (v_max − v_min)/2^b, n in [−2^(b−1), 2^(b−1) − 1] (two's
// complement, as the board returns it); inputs round to the nearest code (half up, floor(x + ½): independent of
// the FPU rounding mode) and clip at the end codes, so the top of the range reads v_max − LSB.
#include <cstdint>
#include <limits>

namespace stc::sim {

struct AdcParams {
  int bits = 16;
  double v_min_volts = -10.0;
  double v_max_volts = 10.0;
};

class Adc {
 public:
  /// The code reported for a missing sample (dropout, NaN input): outside every b ≤ 24-bit range.
  static constexpr std::int32_t kNoCounts = std::numeric_limits<std::int32_t>::min();

  /// Throws InputError unless 2 ≤ bits ≤ 24 and v_min < v_max, both finite.
  explicit Adc(const AdcParams& params);

  std::int32_t counts(double volts) const;  ///< kNoCounts for NaN
  double volts(std::int32_t counts) const;  ///< NaN for kNoCounts
  double lsb_volts() const { return lsb_; }
  std::int32_t min_counts() const { return lo_; }
  std::int32_t max_counts() const { return hi_; }
  const AdcParams& params() const { return params_; }

 private:
  AdcParams params_;
  double mid_, lsb_;
  std::int32_t lo_, hi_;
};

}  // namespace stc::sim
