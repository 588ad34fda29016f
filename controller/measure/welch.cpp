// Welch's PSD with pwelch's defaults (controller/measure/welch.hpp holds the layout): the segment length 2N/9 in
// integer arithmetic, the symmetric Hamming window, and an FFTW r2c plan per RealFft, made and destroyed under one
// process-wide lock.
#include "controller/measure/welch.hpp"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <mutex>
#include <new>
#include <numbers>

#include "core/error.hpp"

namespace stc::control {
namespace {

// FFTW's planner (and fftw_destroy_plan) is not thread-safe: every plan of this library is made and destroyed
// under this lock. Executing a plan is thread-safe.
std::mutex& planner_mutex() {
  static std::mutex m;
  return m;
}

std::size_t next_pow2(std::size_t n) {
  std::size_t p = 1;
  while (p < n) p <<= 1;
  return p;
}

}  // namespace

WelchLayout WelchLayout::matlab_default(std::size_t n) {
  require_param(n >= 18 && n <= (1u << 20), "window", static_cast<double>(n), "18 <= samples <= 1048576");
  WelchLayout w;
  w.record = n;
  // fix(N / 4.5) in exact integer arithmetic: 2N / 9.
  w.segment = (2 * n) / 9;
  w.overlap = w.segment / 2;
  w.step = w.segment - w.overlap;
  w.segments = (n - w.overlap) / w.step;
  w.nfft = std::max<std::size_t>(256, next_pow2(w.segment));
  w.bins = w.nfft / 2 + 1;
  return w;
}

std::vector<double> hamming_symmetric(std::size_t length) {
  std::vector<double> w(length, 1.0);
  if (length < 2) return w;
  const double d = static_cast<double>(length - 1);
  for (std::size_t k = 0; k < length; ++k)
    w[k] = 0.54 - 0.46 * std::cos(2.0 * std::numbers::pi * static_cast<double>(k) / d);
  return w;
}

RealFft::RealFft(std::size_t nfft) : nfft_(nfft) {
  require_param(nfft >= 2 && nfft % 2 == 0, "nfft", static_cast<double>(nfft), "an even FFT length");
  in_ = fftw_alloc_real(nfft);
  out_ = fftw_alloc_complex(nfft / 2 + 1);
  if (!in_ || !out_) {
    fftw_free(in_);
    fftw_free(out_);
    throw std::bad_alloc();
  }
  for (std::size_t k = 0; k < nfft; ++k) in_[k] = 0.0;
  {
    std::lock_guard<std::mutex> lock(planner_mutex());
    plan_ = fftw_plan_dft_r2c_1d(static_cast<int>(nfft), in_, static_cast<fftw_complex*>(out_),
                                 FFTW_ESTIMATE | FFTW_PRESERVE_INPUT);
  }
  if (!plan_) {
    fftw_free(in_);
    fftw_free(out_);
    throw std::runtime_error("FFTW could not plan a real FFT of length " + std::to_string(nfft));
  }
}

RealFft::~RealFft() {
  {
    std::lock_guard<std::mutex> lock(planner_mutex());
    fftw_destroy_plan(static_cast<fftw_plan>(plan_));
  }
  fftw_free(in_);
  fftw_free(out_);
}

void RealFft::power(double* power_out) {
  fftw_execute(static_cast<fftw_plan>(plan_));
  const auto* X = static_cast<const fftw_complex*>(out_);
  for (std::size_t k = 0; k <= nfft_ / 2; ++k) power_out[k] = X[k][0] * X[k][0] + X[k][1] * X[k][1];
}

Welch::Welch(std::size_t record, double sample_rate_hz)
    : layout_(WelchLayout::matlab_default(record)),
      window_(hamming_symmetric(layout_.segment)),
      scale_(0.0),
      fft_(layout_.nfft),
      power_(layout_.bins) {
  require_param(std::isfinite(sample_rate_hz) && sample_rate_hz > 0, "sample_rate_hz", sample_rate_hz,
                "a positive rate");
  double u = 0.0;
  for (double w : window_) u += w * w;
  scale_ = 1.0 / (sample_rate_hz * u);
}

void Welch::psd(std::span<const double> x, std::span<double> out) {
  if (x.size() != layout_.record || out.size() != layout_.bins)
    throw std::invalid_argument("Welch::psd: record or output of the wrong length");
  for (double& o : out) o = 0.0;
  double* in = fft_.input();
  for (std::size_t s = 0; s < layout_.segments; ++s) {
    const std::size_t start = s * layout_.step;
    for (std::size_t n = 0; n < layout_.segment; ++n) in[n] = window_[n] * x[start + n];
    fft_.power(power_.data());
    for (std::size_t k = 0; k < layout_.bins; ++k) out[k] += bin_scale(k) * power_[k];
  }
  const double inv_k = 1.0 / static_cast<double>(layout_.segments);
  for (double& o : out) o *= inv_k;
}

double Welch::rms(std::span<const double> psd) {
  double s = 0.0;
  for (double p : psd) s += p * p;
  return std::sqrt(s / static_cast<double>(psd.size()));
}

}  // namespace stc::control
