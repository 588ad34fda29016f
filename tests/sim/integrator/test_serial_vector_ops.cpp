// The optimised serial vector kernels (sim/integrator/serial_vector_ops.hpp) against SUNDIALS' own, on the
// same data: every case of the linear sum (a, b = ±1, equal, opposite, general; z aliasing x or y), scaling
// (in place, ±1), the WRMS norm, the fused linear combination and scale-add-multi: bit for bit equal.
#include <gtest/gtest.h>

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include <memory>
#include <random>
#include <type_traits>
#include <vector>

#include "sim/integrator/serial_vector_ops.hpp"

namespace stc::sim {
namespace {

struct ContextFree {
  void operator()(SUNContext c) const noexcept { SUNContext_Free(&c); }
};
struct VectorFree {
  void operator()(N_Vector v) const noexcept { N_VDestroy(v); }
};
using VectorPtr = std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorFree>;

class SerialVectorOps : public ::testing::Test {
 protected:
  static constexpr sunindextype kN = 183;  // the fitted plant's state
  void SetUp() override {
    SUNContext c = nullptr;
    ASSERT_EQ(SUNContext_Create(nullptr, &c), 0);
    ctx_.reset(c);
    lib_.reset(N_VNew_Serial(kN, c));
    N_VEnableFusedOps_Serial(lib_.get(), SUNTRUE);
    ours_.reset(N_VClone(lib_.get()));
    detail::install_serial_vector_ops(ours_.get());
  }
  /// Five vectors of each kind, the same random data in both.
  void fill(std::vector<VectorPtr>& lib, std::vector<VectorPtr>& ours, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-2.0, 2.0);
    for (int k = 0; k < 5; ++k) {
      lib.emplace_back(N_VClone(lib_.get()));
      ours.emplace_back(N_VClone(ours_.get()));  // clones carry the installed ops, as CVODE's do
      for (sunindextype i = 0; i < kN; ++i)
        NV_Ith_S(lib.back().get(), i) = NV_Ith_S(ours.back().get(), i) = u(rng) * (i % 7 == 0 ? 1e-3 : 1.0);
    }
  }
  static void expect_same(N_Vector a, N_Vector b, const char* what) {
    for (sunindextype i = 0; i < kN; ++i) ASSERT_EQ(NV_Ith_S(a, i), NV_Ith_S(b, i)) << what << " element " << i;
  }
  std::unique_ptr<std::remove_pointer_t<SUNContext>, ContextFree> ctx_;
  VectorPtr lib_, ours_;
};

TEST_F(SerialVectorOps, LinearSumEveryCase) {
  const double cases[][2] = {{1, 1}, {1, -1}, {-1, 1}, {1, 0.3}, {0.3, 1}, {-1, 0.3}, {0.3, -1},
                             {0.7, 0.7}, {0.7, -0.7}, {0.3, 2.5}, {1, 0}, {0, 0}};
  for (int alias = 0; alias < 3; ++alias)  // z separate, z = y, z = x
    for (const auto& c : cases) {
      std::vector<VectorPtr> l, o;
      fill(l, o, 11);
      N_Vector zl = alias == 0 ? l[2].get() : alias == 1 ? l[1].get() : l[0].get();
      N_Vector zo = alias == 0 ? o[2].get() : alias == 1 ? o[1].get() : o[0].get();
      N_VLinearSum(c[0], l[0].get(), c[1], l[1].get(), zl);
      N_VLinearSum(c[0], o[0].get(), c[1], o[1].get(), zo);
      expect_same(zl, zo, "linear sum");
    }
}

TEST_F(SerialVectorOps, ScaleNormsAndElementwise) {
  for (double c : {1.0, -1.0, 0.37}) {
    std::vector<VectorPtr> l, o;
    fill(l, o, 12);
    N_VScale(c, l[0].get(), l[1].get());
    N_VScale(c, o[0].get(), o[1].get());
    expect_same(l[1].get(), o[1].get(), "scale");
    N_VScale(c, l[2].get(), l[2].get());
    N_VScale(c, o[2].get(), o[2].get());
    expect_same(l[2].get(), o[2].get(), "scale in place");
  }
  std::vector<VectorPtr> l, o;
  fill(l, o, 13);
  EXPECT_EQ(N_VWrmsNorm(l[0].get(), l[1].get()), N_VWrmsNorm(o[0].get(), o[1].get()));
  EXPECT_EQ(N_VMaxNorm(l[0].get()), N_VMaxNorm(o[0].get()));
  N_VProd(l[0].get(), l[1].get(), l[2].get());
  N_VProd(o[0].get(), o[1].get(), o[2].get());
  expect_same(l[2].get(), o[2].get(), "prod");
  N_VDiv(l[0].get(), l[1].get(), l[3].get());
  N_VDiv(o[0].get(), o[1].get(), o[3].get());
  expect_same(l[3].get(), o[3].get(), "div");
  N_VAbs(l[0].get(), l[4].get());
  N_VAbs(o[0].get(), o[4].get());
  expect_same(l[4].get(), o[4].get(), "abs");
  N_VInv(l[1].get(), l[4].get());
  N_VInv(o[1].get(), o[4].get());
  expect_same(l[4].get(), o[4].get(), "inv");
  N_VAddConst(l[1].get(), 0.25, l[4].get());
  N_VAddConst(o[1].get(), 0.25, o[4].get());
  expect_same(l[4].get(), o[4].get(), "add const");
  N_VConst(0.125, l[4].get());
  N_VConst(0.125, o[4].get());
  expect_same(l[4].get(), o[4].get(), "const");
}

TEST_F(SerialVectorOps, FusedLinearCombinationAndScaleAddMulti) {
  double c[] = {1.0, -0.5, 0.25, 2.0, -3.0};
  double c2[] = {0.3, -0.5, 0.25, 2.0, -3.0};
  for (int nvec : {1, 2, 3, 5})
    for (int into_first = 0; into_first < 2; ++into_first)
      for (double* coef : {c, c2}) {
        std::vector<VectorPtr> l, o;
        fill(l, o, 14);
        N_Vector xl[5], xo[5];
        for (int k = 0; k < 5; ++k) xl[k] = l[k].get(), xo[k] = o[k].get();
        std::vector<VectorPtr> zl, zo;
        fill(zl, zo, 15);
        N_Vector outl = into_first ? xl[0] : zl[0].get(), outo = into_first ? xo[0] : zo[0].get();
        ASSERT_EQ(N_VLinearCombination(nvec, coef, xl, outl), 0);
        ASSERT_EQ(N_VLinearCombination(nvec, coef, xo, outo), 0);
        expect_same(outl, outo, "linear combination");
      }
  for (int nvec : {1, 3}) {
    std::vector<VectorPtr> l, o, yl, yo;
    fill(l, o, 16);
    fill(yl, yo, 17);
    N_Vector Yl[3] = {l[1].get(), l[2].get(), l[3].get()}, Yo[3] = {o[1].get(), o[2].get(), o[3].get()};
    N_Vector Zl[3] = {yl[0].get(), yl[1].get(), yl[2].get()}, Zo[3] = {yo[0].get(), yo[1].get(), yo[2].get()};
    ASSERT_EQ(N_VScaleAddMulti(nvec, c2, l[0].get(), Yl, Zl), 0);
    ASSERT_EQ(N_VScaleAddMulti(nvec, c2, o[0].get(), Yo, Zo), 0);
    for (int k = 0; k < nvec; ++k) expect_same(Zl[k], Zo[k], "scale add multi");
    ASSERT_EQ(N_VScaleAddMulti(nvec, c2, l[0].get(), Yl, Yl), 0);  // in place
    ASSERT_EQ(N_VScaleAddMulti(nvec, c2, o[0].get(), Yo, Yo), 0);
    for (int k = 0; k < nvec; ++k) expect_same(Yl[k], Yo[k], "scale add multi in place");
  }
}

}  // namespace
}  // namespace stc::sim
