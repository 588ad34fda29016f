#pragma once
// Welch's power spectral density with MATLAB pwelch's defaults (what App H.4 calls: pwelch(x, [], [], [], fs,
// 'onesided')), the reference the PSD method's sliding estimate must equal (tests/vectors/gen_welch.py checks
// it against scipy.signal.welch).
//
// pwelch's defaults for an N-sample record (MATLAB's welchparse / computeperiodogram):
//   L = fix(N / 4.5)           segment length: "8 segments with 50 % overlap", (8 − 7·0.5) = 4.5
//   noverlap = fix(L / 2)      50 %
//   K = fix((N − noverlap) / (L − noverlap))   segments: 512 → L 113, step 57, K 8 (the flooring gives 7 for
//                                              some lengths, e.g. 2050 → L 455, K 7, as MATLAB does)
//   nfft = max(256, 2^nextpow2(L))             each segment zero-padded
//   window: symmetric Hamming, w[n] = 0.54 − 0.46 cos(2π n / (L − 1))
//   no detrending (unlike scipy's default), one-sided density:
//   P[k] = c_k / (K fs Σw²) Σ_segments |Σ_n w[n] x[s + n] e^{−2πi k n / nfft}|², c_k = 1 at DC and Nyquist, else 2.
// The samples after the last segment (N − (K − 1)·step − L of them; none for N = 512) are not used.
//
// FFTW plans are made in constructors with FFTW_ESTIMATE under one process-wide lock (the planner is not
// thread-safe); fftw_execute on the plan is, so separate Welch objects may run in separate threads.
#include <cstddef>
#include <memory>
#include <span>
#include <vector>

namespace stc::control {

struct WelchLayout {
  std::size_t record = 0;    ///< N
  std::size_t segment = 0;   ///< L
  std::size_t overlap = 0;   ///< noverlap
  std::size_t step = 0;      ///< L − noverlap
  std::size_t segments = 0;  ///< K
  std::size_t nfft = 0;
  std::size_t bins = 0;  ///< nfft / 2 + 1 (one-sided, nfft even)
  /// InputError("window", ...) unless 18 ≤ n ≤ 2^20 (L ≥ 4 so that a Hamming window and 50 % overlap exist).
  static WelchLayout matlab_default(std::size_t n);
};

/// MATLAB hamming(L) ('symmetric').
std::vector<double> hamming_symmetric(std::size_t length);

/// One real FFT of size nfft, r2c, out-of-place, planned once; the input buffer keeps its zero padding.
class RealFft {
 public:
  explicit RealFft(std::size_t nfft);
  ~RealFft();
  RealFft(const RealFft&) = delete;
  RealFft& operator=(const RealFft&) = delete;
  std::size_t nfft() const { return nfft_; }
  /// The input buffer (nfft doubles; write the first L, the rest stays 0) and |X_k|² of the last transform.
  double* input() { return in_; }
  /// Transform input(); power[k] = |X_k|², k = 0 … nfft/2. Allocation-free.
  void power(double* power_out);

 private:
  std::size_t nfft_;
  double* in_ = nullptr;
  void* out_ = nullptr;   // fftw_complex[nfft/2 + 1]
  void* plan_ = nullptr;  // fftw_plan
};

class Welch {
 public:
  Welch(std::size_t record, double sample_rate_hz);  ///< InputError for a bad record length or rate
  const WelchLayout& layout() const { return layout_; }
  const std::vector<double>& window() const { return window_; }
  /// c_k / (fs Σw²) for bin k: multiplies |X_k|² into a one-segment density.
  double bin_scale(std::size_t k) const { return k == 0 || 2 * k == layout_.nfft ? scale_ : 2.0 * scale_; }
  /// The one-sided PSD of x (x.size() == record, out.size() == bins), psia²/Hz for psia. Allocation-free.
  void psd(std::span<const double> x, std::span<double> out);
  /// Eq 4.14: sqrt(mean over the bins of P²).
  static double rms(std::span<const double> psd);

 private:
  WelchLayout layout_;
  std::vector<double> window_;
  double scale_;  // 1 / (fs Σw²)
  RealFft fft_;
  std::vector<double> power_;
};

}  // namespace stc::control
