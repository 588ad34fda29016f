#pragma once
// The model-based leading-edge estimator, method `template`: each sample's stations (as ratios to their tare)
// are fitted to the identified wall-pressure template p/p_tare = g(x_i − x_LE) by least squares over x_LE, which
// places the LE between the stations from the shape of the jump and the recovery behind it rather than from one
// threshold; the fits are then fused over time by a scalar Kalman filter with the LE's identified dynamics and
// the measured ramp angle. It reports a state (in the array, upstream of the first station, beyond the last, no
// train) and a per-sample variance.
//
// Cost: one coarse scan of the duct (0.4 in) and one fine scan (0.04 in) around its best point, then a
// parabola through the fine minimum; about a thousand template evaluations per sample. update() never
// allocates, throws nor locks.
#include <array>
#include <cstddef>
#include <memory>
#include <string_view>
#include <vector>

#include "controller/measure/le_estimator.hpp"
#include "controller/measure/le_template.hpp"

namespace stc::control {

/// One sample's fit before the filter.
struct TemplateFit {
  bool valid = false;   ///< enough stations and denominators to fit
  LeState state = LeState::in_array;
  double x_in = 0.0;    ///< the least-squares LE (meaningless when state is beyond or no_train)
  double var_in2 = 0.0; ///< its variance, from the sum of squares' curvature and the template's residual σ
  double x_static_in = 0.0;  ///< the static map's LE at this sample's φ and P0 (NaN: no dynamics to apply)
  double last_active_in = 0.0;  ///< the last station that took part in the fit
  bool past_active = false;     ///< the fit lies past it: no station sees the LE
  StationMask excluded = 0;
};

/// The scalar Kalman filter on x_LE, and the state it reports; one step per sample. The track is held through
/// fits that no station sees (past the last active station) at that station; only no_train drops it.
class TemplateFilter {
 public:
  TemplateFilter(const LeFilterParams& p, double sample_rate_hz);
  void step(const TemplateFit& fit, const UsedSpan& span);
  void reset();
  bool tracking() const { return tracking_; }
  /// The estimate and its variance: the track's, or where no station sees the LE in a blind stretch, those of the
  /// dynamics' prior cut at the last active station.
  double x_in() const { return out_; }
  double var_in2() const { return out_var_; }
  LeState state() const { return state_; }

 private:
  void predict(const TemplateFit& fit);
  void update(double z_in, double r_in2);
  /// The state from this sample's verdict "beyond the span" (smoothed) and the estimate.
  void decide(bool beyond_fit, const UsedSpan& span);
  /// No station sees the LE, and the span's last station is out: the estimate from the dynamics and the cut.
  void blind(double c_in, const UsedSpan& span);

  LeFilterParams p_;
  double dt_s_;
  double beyond_gain_;  ///< the smoothing of the beyond verdicts per sample (1: none)
  bool tracking_ = false;
  double x_ = 0.0, var_ = 0.0;
  double out_ = 0.0, out_var_ = 0.0;  ///< what x_in() and var_in2() report
  double beyond_ = 0.0;  ///< the smoothed share of recent fits past the array
  LeState state_ = LeState::no_train;
};

class TemplateEstimator final : public LeEstimator {
 public:
  /// `tare` may be null: the template's own tare ratios times P0 are the denominators until set_tare().
  TemplateEstimator(const MeasureConfig& c, std::shared_ptr<const LeTemplate> t, const Tare* tare);
  std::string_view name() const override { return "template"; }
  double update(const Sample& s) override;
  void reset() override;
  void set_tare(const Tare& tare) noexcept override;
  LeState state() const override { return filter_.state(); }
  /// The estimate's variance, in² (0 when no track is held): the filter's times variance_scale, or in a blind
  /// stretch that of the cut prior.
  double variance_in2() const override { return filter_.tracking() ? filter_.var_in2() : 0.0; }
  /// The filter's estimate, in, whatever the state reports (meaningful while variance_in2() > 0).
  double filter_x_in() const { return filter_.x_in(); }
  /// The last sample's fit, before the filter.
  const TemplateFit& last_fit() const { return fit_; }
  /// The fit alone (no filter, no output state): what identification tunes the filter on.
  TemplateFit fit(const Sample& s);

 private:
  MeasureConfig cfg_;
  UsedSpan span_;  ///< the used stations' span, which the states refer to
  std::shared_ptr<const LeTemplate> t_;
  StationScreen screen_;
  TemplateFilter filter_;
  std::array<double, kStations> tare_psia_ = Sample::filled(Sample::kMissing);
  double tare_p0_psia_ = Sample::kMissing;  // the tare's P0: the denominators follow P0 from it
  TemplateFit fit_;
  /// The profiles blended at the sample's P0, kept while P0 stays in the same 0.05 psia step (P0 moves
  /// slowly; a blend is a few thousand multiply-adds). Sized at construction.
  std::vector<double> table_;
  long long table_key_ = 0;
  bool table_valid_ = false;
};

}  // namespace stc::control
