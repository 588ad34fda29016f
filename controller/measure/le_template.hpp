#pragma once
// The wall-pressure template of the model-based leading-edge estimator (TemplateEstimator): how the stations'
// pressure, as a ratio to their tare, depends on a station's distance from the LE, ξ = x_station − x_LE, with the
// statistics that fuse the samples over time. It is identified from runs whose LE is known (the plant's truth, a
// rig's shadowgraph track) by identify_le_template(); scenarios/le_template_file.hpp reads and writes it.
//
// Why a ratio to the tare: upstream of the LE the core is supersonic and each station reads its own tare
// (Fanno) pressure, so the ratio is 1 whatever P0 is; behind the LE the jump and the recovery scale with the
// station's own pressure too, so one template serves a range of Reynolds numbers. Where it does not (the
// recovery's length changes with Re), profiles identified at several P0 are interpolated.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "controller/measure/measure_config.hpp"
#include "controller/measure/sample.hpp"
#include "controller/measure/tare.hpp"

namespace stc::control {

/// One profile: the mean of p / p_tare at ξ_k = xi_min_in + k · xi_step_in (k < xi_points) for the LE at
/// x_j = x_le_min_in + j · x_le_step_in (j < x_le_points), at one operating point; row-major by x_j.
struct LeTemplateProfile {
  double p0_psia = 0.0;
  std::vector<double> ratio;
  /// The LE's static map at this P0, x_s = Σ map[k] φ^k (in, deg): where the filter's dynamics pull the LE.
  std::array<double, 4> map{};
  /// The angles the map was fitted over: outside them a cubic says nothing, so φ is held at the nearer end
  /// (a loop that drives the ramp past the identification runs' angles must not pull the LE off the duct).
  double map_phi_lo_deg = 0.0, map_phi_hi_deg = 90.0;
};

/// How the per-sample fits are fused (a scalar Kalman filter on x_LE).
struct LeFilterParams {
  double q_in_per_sqrt_s = 3.0;  ///< the LE's random walk, in/√s (process noise)
  double r_scale = 3.0;          ///< measurement variance = r_scale × the fit's own variance
  double r_floor_in = 0.02;      ///< the fit's standard deviation is never taken below this, in
  /// The LE's identified dynamics: dx/dt = (x_s(φ_meas, P0) − x)/τ, x_s the profiles' static maps blended at
  /// P0 as their ratios are. τ = 0: a pure random walk (no model of the ramp's effect).
  double tau_s = 0.0;
  /// The LE's rms distance from where the dynamics alone put it (identified on runs whose LE is known, in): the
  /// spread of the prior where no station sees the LE, a stretch the span's last station, dead, leaves blind.
  /// 0: the dynamics' value itself.
  double wander_sigma_in = 0.0;
  /// The filter's variance times this is the estimate's reported variance: the mean of (error² / variance) over
  /// the identification runs' in-array samples, so that the reported variance is the error's (the tuned q and
  /// r_scale make the filter's own variance a fusion weight, far below the error). 1: the filter's as it is.
  double variance_scale = 1.0;
  /// Beyond the last station the fits' verdicts are smoothed with this time constant (the shock foot's
  /// jitter flips the last station's jump on and off while the LE sits at it). 0: each fit decides alone.
  double beyond_smoothing_s = 0.0;
};

/// Why the LE's own position is a second dimension: the pressure recovered behind the train at a given distance
/// from its LE depends on where the LE is (the supersonic friction loss ahead of it, Eq 5.15's P_BP slope). A
/// profile of ξ alone mistakes that level for a shift of the LE; with the station nearest the LE missing, the
/// recovery's level is all that places it.
struct LeTemplate {
  double xi_min_in = -12.0;
  double xi_step_in = 0.1;
  std::size_t xi_points = 0;
  double x_le_min_in = 0.0;
  double x_le_step_in = 2.0;
  std::size_t x_le_points = 1;
  std::vector<LeTemplateProfile> profiles;  ///< at increasing p0_psia, each x_le_points × xi_points
  /// Each station's tare as p/P0: the denominators when no tare was measured (set_tare not called).
  std::array<double, kStations> tare_p_over_p0 = Sample::filled(Sample::kMissing);
  double residual_sigma = 0.05;    ///< rms of a station's ratio about the template (the fit's noise)
  double no_train_below_deg = 0.0;  ///< below this measured ramp angle no train was ever seen formed
  LeFilterParams filter;
  double identified_rate_hz = 0.0;  ///< the sample rate of the runs it was identified from (for the record)

  std::size_t table_size() const { return xi_points * x_le_points; }
  /// The profiles' tables blended linearly at p0 (clamped at the ends) into `out` (table_size() values).
  void blend_into(double p0_psia, double* out) const;
  /// The static map's LE at φ and P0 (the profiles' maps, blended as blend_into() blends their tables).
  double static_x_in(double phi_deg, double p0_psia) const;
};

/// InputError naming the offending field for anything a TemplateEstimator could not use.
void validate(const LeTemplate& t);

/// A blended table's ratio at ξ for the LE at x_le: bilinear, flat beyond the grid's ends in both.
inline double table_ratio(const LeTemplate& t, const double* table, double xi_in, double x_le_in) {
  const std::size_t n = t.xi_points, m = t.x_le_points;
  double v = (x_le_in - t.x_le_min_in) / t.x_le_step_in;
  std::size_t j = 0;
  double g = 0.0;
  if (m > 1 && v >= static_cast<double>(m - 1)) {
    j = m - 2;
    g = 1.0;
  } else if (m > 1 && v > 0.0) {
    j = static_cast<std::size_t>(v);
    g = v - static_cast<double>(j);
  }
  const double u = (xi_in - t.xi_min_in) / t.xi_step_in;
  std::size_t k = 0;
  double f = 0.0;
  if (u >= static_cast<double>(n - 1)) {
    k = n - 2;
    f = 1.0;
  } else if (u > 0.0) {
    k = static_cast<std::size_t>(u);
    f = u - static_cast<double>(k);
  }
  const double* a = table + j * n + k;
  const double ra = a[0] + f * (a[1] - a[0]);
  if (g == 0.0) return ra;
  const double* b = a + n;
  const double rb = b[0] + f * (b[1] - b[0]);
  return ra + g * (rb - ra);
}

/// One run with its LE known, for identification.
struct TemplateRun {
  std::vector<Sample> samples;
  std::vector<double> x_true_in;      ///< the LE at each sample (plant truth, optical track)
  std::vector<std::uint8_t> formed;   ///< 1 where a started shock train is formed
  Tare tare;                          ///< the run's measured tare
  double tare_p0_psia = 0.0;          ///< P0 over the tare's samples (the template's tare ratios)
  double sample_rate_hz = 1000.0;
};

struct TemplateIdentifyOptions {
  double xi_min_in = -12.0, xi_max_in = 20.0, xi_step_in = 0.1;
  double x_le_min_in = 0.0, x_le_max_in = 24.0, x_le_step_in = 2.0;  ///< the LE's own grid
  double p0_group_psia = 1.0;         ///< runs whose mean P0 agree within this share one profile
  std::size_t min_bin_samples = 20;   ///< a bin with fewer is filled from its neighbours
  MeasureConfig measure;              ///< stations, screen, edge values (the tuning runs the estimator with it)
  bool tune_filter = true;            ///< choose q and r_scale by the e_RMS on the identification runs
};

/// The template of `runs`: per P0 group, the mean ratio in each (x_LE, ξ) bin over every formed sample and good
/// station (a bin without samples: from the ξ-only profile, offset to meet its row's nearest known bin);
/// the tare ratios; the residual σ; the lowest angle with a train; the LE's first-order dynamics and static map
/// by least squares on the truth; q and r_scale by a grid search on the runs' e_RMS. InputError when the runs
/// cannot inform it (no formed sample, no tare).
LeTemplate identify_le_template(const std::vector<TemplateRun>& runs, const TemplateIdentifyOptions& o);

}  // namespace stc::control
