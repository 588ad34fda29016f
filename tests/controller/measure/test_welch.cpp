// Welch with MATLAB pwelch's defaults against scipy.signal.welch (tests/vectors/gen_welch.py, committed output).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "controller/measure/welch.hpp"
#include "tests/common/expect_input_error.hpp"

namespace stc::control {
namespace {

struct Vector {
  std::vector<double> x, f_hz, psd;
  std::map<std::string, double> header;  // "n", "fs_hz", "segment", ... from the second comment line
};

Vector load(const std::string& name) {
  Vector v;
  const std::string dir = STC_TEST_VECTORS_DIR;
  std::ifstream fx(dir + "/welch_" + name + "_x.csv");
  EXPECT_TRUE(fx.good()) << name;
  for (double d; fx >> d;) v.x.push_back(d);
  std::ifstream fp(dir + "/welch_" + name + "_psd.csv");
  EXPECT_TRUE(fp.good()) << name;
  std::string line;
  while (std::getline(fp, line)) {
    if (line.rfind("# n=", 0) == 0) {
      std::istringstream ss(line.substr(2));
      for (std::string kv; ss >> kv;) {
        const auto eq = kv.find('=');
        v.header[kv.substr(0, eq)] = std::stod(kv.substr(eq + 1));
      }
      continue;
    }
    if (line.empty() || line[0] == '#' || line[0] == 'f') continue;
    const auto comma = line.find(',');
    v.f_hz.push_back(std::stod(line.substr(0, comma)));
    v.psd.push_back(std::stod(line.substr(comma + 1)));
  }
  return v;
}

TEST(WelchLayout, MatlabDefaultsFor512Samples) {
  // L = fix(512 / 4.5) = 113, noverlap = 56, K = fix(456 / 57) = 8, nfft = max(256, 128) = 256.
  const auto w = WelchLayout::matlab_default(512);
  EXPECT_EQ(w.segment, 113u);
  EXPECT_EQ(w.overlap, 56u);
  EXPECT_EQ(w.step, 57u);
  EXPECT_EQ(w.segments, 8u);
  EXPECT_EQ(w.nfft, 256u);
  EXPECT_EQ(w.bins, 129u);
  EXPECT_EQ((w.segments - 1) * w.step + w.segment, 512u);  // the 8 segments cover the record exactly
}

TEST(WelchLayout, FlooringAsMatlabForOtherLengths) {
  // 2050: L = fix(455.6) = 455, noverlap 227, K = fix(1823 / 228) = 7, nfft = 512.
  const auto w = WelchLayout::matlab_default(2050);
  EXPECT_EQ(w.segment, 455u);
  EXPECT_EQ(w.overlap, 227u);
  EXPECT_EQ(w.segments, 7u);
  EXPECT_EQ(w.nfft, 512u);
  // 9 · k / 2 exactly: N = 4.5 L → L = N / 4.5 with no rounding.
  EXPECT_EQ(WelchLayout::matlab_default(4500).segment, 1000u);
  EXPECT_EQ(WelchLayout::matlab_default(4499).segment, 999u);
}

TEST(WelchLayout, TooShortIsAnInputError) {
  testing::expect_input_error([] { WelchLayout::matlab_default(17); }, "window");
}

TEST(Hamming, SymmetricAsMatlab) {
  const auto w = hamming_symmetric(113);
  ASSERT_EQ(w.size(), 113u);
  EXPECT_NEAR(w[0], 0.08, 1e-15);
  EXPECT_NEAR(w[112], 0.08, 1e-15);
  EXPECT_NEAR(w[56], 1.0, 1e-15);
  EXPECT_NEAR(w[28], 0.54, 1e-15);  // cos(π/2) = 0
  for (std::size_t k = 0; k < 113; ++k) EXPECT_NEAR(w[k], w[112 - k], 1e-15) << k;
}

class WelchVsScipy : public ::testing::TestWithParam<const char*> {};

TEST_P(WelchVsScipy, EveryBinTo1e10Relative) {
  const Vector v = load(GetParam());
  ASSERT_FALSE(v.x.empty());
  const double fs = v.header.at("fs_hz");
  Welch welch(v.x.size(), fs);
  const auto& L = welch.layout();
  // The layout the script computed on its own.
  EXPECT_EQ(static_cast<double>(L.segment), v.header.at("segment"));
  EXPECT_EQ(static_cast<double>(L.overlap), v.header.at("overlap"));
  EXPECT_EQ(static_cast<double>(L.segments), v.header.at("segments"));
  EXPECT_EQ(static_cast<double>(L.nfft), v.header.at("nfft"));
  ASSERT_EQ(L.bins, v.psd.size());
  std::vector<double> psd(L.bins);
  welch.psd(v.x, psd);
  double worst = 0.0;
  for (std::size_t k = 0; k < L.bins; ++k) {
    ASSERT_GT(v.psd[k], 0.0);
    const double rel = std::abs(psd[k] - v.psd[k]) / v.psd[k];
    worst = std::max(worst, rel);
    EXPECT_LE(rel, 1e-10) << GetParam() << " bin " << k << " (" << v.f_hz[k] << " Hz)";
  }
  EXPECT_NEAR(Welch::rms(psd), v.header.at("psd_rms"), 1e-10 * v.header.at("psd_rms"));
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", worst);
  RecordProperty("worst_relative_error", buf);
}

INSTANTIATE_TEST_SUITE_P(Vectors, WelchVsScipy, ::testing::Values("n512_fs10000", "n512_fs1000", "n2050_fs1000"));

TEST(Welch, ConstantRecordIsTheWindowsDcLeakage) {
  // No detrending: a constant c gives P[k] = c_k c² |W(k)|² / (fs Σw²), W the window's zero-padded DFT.
  // At DC, W(0) = Σw, so P[0] = c² (Σw)² / (fs Σw²) — a closed form independent of the FFT.
  const double c = 5.0, fs = 1000.0;
  Welch welch(512, fs);
  std::vector<double> x(512, c), psd(welch.layout().bins);
  welch.psd(x, psd);
  double s1 = 0, s2 = 0;
  for (double w : welch.window()) {
    s1 += w;
    s2 += w * w;
  }
  EXPECT_NEAR(psd[0], c * c * s1 * s1 / (fs * s2), 1e-12 * psd[0]);
}

}  // namespace
}  // namespace stc::control
