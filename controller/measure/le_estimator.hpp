#pragma once
// The six leading-edge methods of Ch IV behind one interface. Each estimator takes one Sample per
// call and returns x_LE in inches, always finite; flags() says how the last value came about (LeFlag bits) and
// excluded() which used stations were skipped. update() never allocates, throws nor locks; the constructors
// allocate, plan FFTs and validate (InputError). Output is a pure function of the samples since reset().
//
//   ratio_125 / ratio_150 / ratio_175  pressure ratio against the tare, PR_des 1.25 / 1.5 / 1.75 (Eq 4.3–4.4)
//   rise_25 / rise_50 / rise_75        pressure rise, ξ 0.25 / 0.5 / 0.75 (Eq 4.5–4.7); rise_50 is x_Meas
//   sigma                              standard deviation, 250-sample window, σ_Des 18 (Eq 4.8–4.12)
//   psd_25 / psd_50 / psd_75           Welch PSD RMS, 512 samples, ξ 0.25 / 0.5 / 0.75 (Eq 4.13–4.15)
//   p_sum                              pressure-sum polynomial (Eq 4.16)
//   p_bp                               back-pressure polynomial (Eq 4.17)
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "controller/measure/locate.hpp"
#include "controller/measure/measure_config.hpp"
#include "controller/measure/sample.hpp"
#include "controller/measure/station_screen.hpp"
#include "controller/measure/tare.hpp"
#include "controller/measure/welch.hpp"

namespace stc::control {

class LeEstimator {
 public:
  virtual ~LeEstimator() = default;
  virtual std::string_view name() const = 0;
  /// One sample → x_LE, in. Allocation-free.
  virtual double update(const Sample& s) = 0;
  virtual void reset() = 0;
  /// The tare from now on, for the methods that use one (the ratio methods; the others ignore it). Copies
  /// it, allocation-free: a stack built before its tare phase takes the tare when it engages.
  virtual void set_tare(const Tare&) noexcept {}
  std::uint32_t flags() const { return flags_; }
  /// The state of the last update. The threshold methods can only say what their edge rules say: no crossing
  /// is `beyond` (they cannot tell it from no train), the first station already crossed is `upstream`.
  virtual LeState state() const {
    if (flags_ & kLeNoCrossing) return LeState::beyond;
    if (flags_ & kLeFirstStation) return LeState::upstream;
    return LeState::in_array;
  }
  /// The variance of the last estimate, in², where the method gives one (the template method); NaN otherwise.
  virtual double variance_in2() const { return std::numeric_limits<double>::quiet_NaN(); }
  StationMask excluded() const { return excluded_; }  ///< used stations skipped at the last update
  double last_in() const { return last_in_; }

 protected:
  double finish(double x_in, std::uint32_t flags, StationMask excluded) {
    last_in_ = x_in;
    flags_ = flags;
    excluded_ = excluded;
    return x_in;
  }
  /// No estimate this sample: repeat the last one (edges.no_crossing_in before the first) with `flags`.
  double hold(std::uint32_t flags, StationMask excluded) {
    return finish(last_in_, flags | kLeHeld, excluded);
  }
  void reset_output(double initial_in) {
    last_in_ = initial_in;
    flags_ = kLeOk;
    excluded_ = 0;
  }

 private:
  double last_in_ = 0.0;
  std::uint32_t flags_ = kLeOk;
  StationMask excluded_ = 0;
};

/// Pressure ratio (Eq 4.3–4.4, H.1). A station without a good tare is always excluded.
class RatioEstimator final : public LeEstimator {
 public:
  RatioEstimator(const MeasureConfig& c, const RatioParams& p, const Tare& tare);
  std::string_view name() const override { return name_; }
  double update(const Sample& s) override;
  void reset() override;
  void set_tare(const Tare& tare) noexcept override;

 private:
  MeasureConfig cfg_;
  RatioParams p_;
  std::array<double, kStations> tare_psia_{};
  StationMask no_tare_ = 0;
  StationScreen screen_;
  std::string name_;
};

/// Pressure rise (Eq 4.5–4.7, H.2): P_1 is the first active station's reading, P_max the largest active one.
class RiseEstimator final : public LeEstimator {
 public:
  RiseEstimator(const MeasureConfig& c, const RiseParams& p);
  std::string_view name() const override { return name_; }
  double update(const Sample& s) override;
  void reset() override;

 private:
  MeasureConfig cfg_;
  RiseParams p_;
  StationScreen screen_;
  std::string name_;
};

/// Standard deviation (Eq 4.8–4.12, H.3). A station is active once it has `window` good samples in a row
/// (its whole window good); the reference is the first active station. Running sums, refreshed exactly from
/// the window every `window` samples so rounding cannot accumulate.
class SigmaEstimator final : public LeEstimator {
 public:
  SigmaEstimator(const MeasureConfig& c, const SigmaParams& p);
  std::string_view name() const override { return name_; }
  double update(const Sample& s) override;
  void reset() override;
  /// σ_i of the last update (psia; NaN for an inactive station).
  const std::array<double, kStations>& sigma_psia() const { return sigma_; }

 private:
  void refresh_sums();
  MeasureConfig cfg_;
  SigmaParams p_;
  StationScreen screen_;
  std::string name_;
  std::vector<double> ring_;  // window × kStations
  std::size_t pos_ = 0, filled_ = 0, since_refresh_ = 0;
  std::array<double, kStations> shift_{}, sum_{}, sum2_{}, last_good_{}, sigma_{};
  std::array<std::size_t, kStations> good_run_{};
  SigmaState state_{};
};

/// PSD (Eq 4.13–4.15, H.4), sliding: at every sample each used station's newest L-sample segment is
/// windowed and transformed once (one FFTW r2c of nfft) and its periodogram kept in a ring; the Welch estimate
/// of the last N samples is the mean of the K periodograms step samples apart — the same segments, the same
/// arithmetic as Welch::psd on that record. A station is active once its last N samples were all good.
class PsdEstimator final : public LeEstimator {
 public:
  PsdEstimator(const MeasureConfig& c, const PsdParams& p);
  std::string_view name() const override { return name_; }
  double update(const Sample& s) override;
  void reset() override;
  /// Ψ_RMS of the last update (NaN for an inactive station).
  const std::array<double, kStations>& psi_rms() const { return psi_; }
  const WelchLayout& layout() const { return layout_; }
  double split() const { return split_; }

 private:
  MeasureConfig cfg_;
  PsdParams p_;
  StationScreen screen_;
  std::string name_;
  WelchLayout layout_;
  std::vector<double> window_, bin_scale_;
  double split_;
  RealFft fft_;
  std::size_t slots_;            // (K − 1)·step + 1 periodograms kept per station
  std::vector<double> history_;  // kStations × L, ring
  std::vector<double> pgram_;    // kStations × slots × bins
  std::vector<double> power_, mean_;
  std::size_t t_ = 0;  // samples since reset
  std::array<double, kStations> last_good_{}, psi_{};
  std::array<std::size_t, kStations> good_run_{};
};

/// A polynomial of Σ of all 14 stations (Eq 4.16, H.5) or of one station (P_BP, Eq 4.17, H.6). The model was
/// fitted on all 14, so a failed station cannot just be dropped from the sum: its last good reading stands in
/// (flagged); with none yet, the output is held.
class PolynomialEstimator final : public LeEstimator {
 public:
  enum class Input { pressure_sum, back_pressure };
  PolynomialEstimator(std::string name, const MeasureConfig& c, const PolynomialParams& p, Input input);
  std::string_view name() const override { return name_; }
  double update(const Sample& s) override;
  void reset() override;
  double input() const { return u_; }  ///< the polynomial's input at the last update (psia)

 private:
  MeasureConfig cfg_;
  PolynomialParams p_;
  Input input_;
  StationScreen screen_;
  std::string name_;
  std::array<double, kStations> last_good_{};
  double u_ = 0.0;
};

/// The Ch IV methods make_estimator knows, in Table 4.2's order of families. make_estimator also knows
/// "template" (template_estimator.hpp), which needs an identified template in MeasureConfig::le_template.
const std::vector<std::string>& estimator_names();
/// The methods' defaults, by name (see the list above). The ratio methods need a tare (InputError "tare"
/// otherwise), the template method a template (InputError "template"); an unknown name is InputError("method", ...).
std::unique_ptr<LeEstimator> make_estimator(std::string_view name, const MeasureConfig& c, const Tare* tare);

}  // namespace stc::control
