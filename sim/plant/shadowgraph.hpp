#pragma once
// The optical truth as the rig had it (§3.1, App E; docs/reference.md): a shadowgraph at 500 frames/s with a
// field of view of ≈ 9 in, the LE read as the middle of the first lambda shock. The plant's truth x_LE is
// sampled at the camera's frame instants; outside the field of view (or with no train) a frame shows no LE
// (NaN). Frames are whole numbers of DAQ samples apart, so a frame always coincides with a sample.
#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace stc::sim {

struct ShadowgraphConfig {
  double frame_rate_hz = 500.0;
  /// The window. The text gives its size (≈ 9 in), not its place, and the runs moved the LE through
  /// 2–18 in: the default sees the whole duct; narrow it to mimic one camera position.
  double x_view_min_in = 0.0;
  double x_view_max_in = 24.0;
  double resolution_in = 0.0;  ///< reading quantised to this step (0: exact)
};

class Shadowgraph {
 public:
  Shadowgraph(const ShadowgraphConfig& c, double sample_rate_hz) : cfg_(c) {
    const double ratio = sample_rate_hz / c.frame_rate_hz;
    require_param(c.frame_rate_hz > 0 && std::fabs(ratio - std::round(ratio)) < 1e-9 && ratio >= 1.0,
                  "frame_rate_hz", c.frame_rate_hz, "a whole fraction of the sample rate");
    require_param(c.x_view_max_in > c.x_view_min_in, "x_view_max_in", c.x_view_max_in, "> x_view_min_in");
    require_param(c.resolution_in >= 0, "resolution_in", c.resolution_in, ">= 0");
    samples_per_frame_ = static_cast<long>(std::llround(ratio));
  }
  /// Sample k (1-based: the first sample after t = 0) is a frame instant.
  bool frame_at(long sample) const { return sample % samples_per_frame_ == 0; }
  /// What a frame shows of the true LE x_le_in.
  double observe(double x_le_in, bool formed) const {
    if (!formed || x_le_in < cfg_.x_view_min_in || x_le_in > cfg_.x_view_max_in)
      return std::numeric_limits<double>::quiet_NaN();
    return cfg_.resolution_in > 0 ? cfg_.resolution_in * std::round(x_le_in / cfg_.resolution_in) : x_le_in;
  }
  long samples_per_frame() const { return samples_per_frame_; }

 private:
  ShadowgraphConfig cfg_;
  long samples_per_frame_ = 2;
};

}  // namespace stc::sim
