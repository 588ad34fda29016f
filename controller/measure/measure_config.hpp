#pragma once
// Configuration of the leading-edge measurement (Ch IV): where the stations are, which ones the array methods
// use, how a failed station is recognised, what the edge rules return, and each method's parameters. Every
// default is the dissertation's; validate() throws stc::InputError naming the parameter.
#include <array>
#include <cstddef>
#include <memory>
#include <vector>

#include "controller/measure/sample.hpp"

namespace stc::control {

struct StationConfig {
  std::array<double, kStations> x_in = kRigStationX_in;  ///< strictly increasing over the used stations
  /// Stations the array methods (ratio, rise, σ, PSD) use. App H uses all 14, P_BP included (its PressArray is
  /// k × 14, "the 14th transducer is the BP transducer"). §4.2's half array is 0b01'0101'0101'0101 (stations 1,
  /// 3, …, 13: 2.376 in apart).
  StationMask used = kAllStations;
  std::size_t back_pressure_station = kBackPressureStation;  ///< the P_BP input of Eq 4.17
};

/// A station is failed at a sample when its reading is NaN, outside (p_min, p_max) — strict, so a channel railed
/// at the ADC's end code is out of range when p_max is set to that code's pressure — or unchanged (bit for bit)
/// over `stuck_samples` consecutive samples. A failed station is excluded, never interpolated through.
struct ScreenConfig {
  std::array<double, kStations> p_min_psia = Sample::filled(0.0);
  std::array<double, kStations> p_max_psia = Sample::filled(100.0);  ///< Endevco 8530C: 0–100 psia
  /// 0 turns the stuck test off. Healthy channels repeat a code now and then (the rig's 16-bit ADC resolves
  /// ≈ 1.5 mpsi, its noise ≈ 5 mpsi): 50 equal samples do not happen by chance.
  std::size_t stuck_samples = 50;
};

/// App H's edge rules (H.1, H.2): no station at or above the level → 0; the first station already at or above
/// it → 24 in. The values are flags more than positions (0 = "no shock seen", 24 = "beyond the array
/// upstream", the unstart side), as App H's PSD code comments say; they are the defaults, not physics.
struct EdgeRule {
  double no_crossing_in = 0.0;
  double at_first_station_in = 24.0;
  /// Not App H (0 turns it off, the default): the pressure-rise method always finds its level, because P_max is
  /// taken over whatever the stations read. With the LE downstream of the last used station the only "rise" is
  /// the supersonic (Fanno) one, a few tens of per cent over the array, and the 50 % level lands mid-duct — a
  /// closed loop holding the LE near the P_BP port then sees a jump of ≈ 8 in. With min_rise_ratio > 0 a sample
  /// whose P_max / P_1 is below it has no shock in view: no_crossing_in (kLeNoCrossing). A normal shock at
  /// M 1.5–1.8 gives 2.5–3.6, the Fanno rise over the array ≈ 1.3, so 1.6 separates them with margin.
  /// A flat array is also what the LE upstream of station 1 gives (the whole array subsonic), so the two are
  /// told apart by P_1 / P0 when P0 is read: above `subsonic_p1_over_p0` it is at_first_station_in (the
  /// supersonic core has p/P0 ≈ 0.17–0.21 over the array, the flow behind a M 1.8 normal shock 0.63).
  double min_rise_ratio = 0.0;
  double subsonic_p1_over_p0 = 0.35;
};

struct LeTemplate;

/// A polynomial in one input: x = Σ c_k u^k (ascending powers).
struct PolynomialParams {
  std::array<double, 4> c{};
  std::size_t degree = 0;
};
/// Eq 4.16: x_Sum = 104.08 − 1.96 S + 1.39e−2 S² − 3.47e−5 S³, S = Σ of the 14 station pressures (H.5).
inline constexpr PolynomialParams kPressureSumEq416{{104.08, -1.96, 1.39e-2, -3.47e-5}, 3};
/// Eq 4.17: x_BP = −218.53 + 45.14 P_BP − 2.16 P_BP².
inline constexpr PolynomialParams kBackPressureEq417{{-218.53, 45.14, -2.16, 0.0}, 2};

struct MeasureConfig {
  StationConfig stations;
  ScreenConfig screen;
  EdgeRule edges;
  double sample_rate_hz = 1000.0;  ///< the PSD (a density in psia²/Hz) and the template method's filter use it
  /// The p_sum and p_bp methods' correlations. They are a rig's own, fitted on its static runs against the optical
  /// LE (§4.1.5); the defaults are the dissertation's rig at Re 7.58e6/ft, and another rig, or the plant, fits its
  /// own (`stc measure --p-sum-coefficients`, `measurement.p_sum_coefficients`).
  PolynomialParams p_sum = kPressureSumEq416;
  PolynomialParams p_bp = kBackPressureEq417;
  /// The template method's identified wall-pressure template (le_template.hpp); null for the other methods.
  std::shared_ptr<const LeTemplate> le_template;
};

/// Pressure ratio against the tare (Eq 4.3–4.4): the first crossing of PR_des.
struct RatioParams {
  double pr_des = 1.5;  ///< Table 4.2 uses 1.50; 1.25 and 1.75 are the other levels of §4.1.1
};

/// Pressure rise (Eq 4.6–4.7): the first crossing of P_1 + ξ (P_max − P_1).
struct RiseParams {
  double xi = 0.5;  ///< x_Meas (§4.3)
};

/// Standard deviation (Eq 4.8–4.12, App H.3): σ_i over the last `window` samples (N − 1 normalisation, as
/// MATLAB's std), divided by the first used station's σ; the maximum's ratio against the two thresholds.
struct SigmaParams {
  std::size_t window = 250;
  double lower = 5.0;       ///< below: hold the midpoint of the last (x1, x2) (assumption 3)
  double upper = 18.0;      ///< at or above: the LE is over the maximum's station (assumption 1)
  double sigma_des = 18.0;  ///< the projection level of Eq 4.12 (§4.1.3 tried 12, 14, 16, 18: the same e_RMS)
};

/// PSD (Eq 4.13–4.15, App H.4): a Welch estimate of each station's last `window` samples with MATLAB pwelch's
/// defaults (symmetric Hamming, 8 segments, 50 % overlap, nfft = max(256, 2^nextpow2(L)), no detrending,
/// one-sided density), the RMS over its bins, the split and the ξ interpolation.
struct PsdParams {
  std::size_t window = 512;
  /// The split between "upstream" (below) and "downstream" (at or above) stations, 0.1 psia²/Hz found at the
  /// dissertation's 10 kHz. pwelch does not remove the mean, so Ψ_RMS is dominated by the mean pressure
  /// (≈ 1.35e−3 P² at 10 kHz) and, being a density, scales as 1/fs: the split used is
  /// split × split_rate_hz / sample_rate_hz, which keeps its meaning (a mean pressure of ≈ 8.6 psia).
  double split = 0.1;
  double split_rate_hz = 10000.0;
  double xi = 0.25;  ///< "the 25 % increase interpolation point" (§4.1.4)
};


/// Throw stc::InputError (param in snake_case) for anything out of range.
void validate(const MeasureConfig& c);
void validate(const RatioParams& p);
void validate(const RiseParams& p);
void validate(const SigmaParams& p);
void validate(const PsdParams& p);
void validate(const PolynomialParams& p);
/// A correlation from its coefficients, ascending powers (1 to 4 finite ones); InputError `param` otherwise.
PolynomialParams polynomial_params(const std::vector<double>& ascending, const char* param = "coefficients");

/// The positions of the first and the last used station, in: the span the LE's states refer to.
struct UsedSpan {
  double first_in = 0.0;
  double last_in = 0.0;
};
/// The span of `stations.used` (InputError "stations" when none is used).
UsedSpan used_span(const StationConfig& stations);

/// The used stations that are not in `excluded`, in order; returns how many (the rest of `out` is untouched).
std::size_t active_stations(StationMask used, StationMask excluded, std::array<std::size_t, kStations>& out);

}  // namespace stc::control
