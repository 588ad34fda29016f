// The LAPACK band solver (sim/integrator/lapack_band_solver.hpp) on its own, against SUNDIALS' band solver
// on the same matrices: the storage hand-over (pointer, LDAB, KL, KU) is right for every shape — mu ≠ ml
// either way round, fill-in larger than the matrix, N = 1 — with and without row interchanges; a singular
// matrix is SUNLS_LUFACT_FAIL (positive: recoverable) naming the same column as SUNDIALS does.
//
// The one test that includes SUNDIALS: it checks an internal part of the wrapper (see CMakeLists.txt).
#include <gtest/gtest.h>

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_band.h>
#include <sunmatrix/sunmatrix_band.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <climits>
#include <limits>
#include <cmath>
#include <memory>
#include <random>
#include <type_traits>
#include <vector>

#include "sim/integrator/lapack_band_solver.hpp"

namespace stc::sim {
namespace {

using detail::lapack_band_fits;
using detail::make_lapack_band_solver;

struct ContextFree {
  void operator()(SUNContext c) const noexcept { SUNContext_Free(&c); }
};
struct MatrixFree {
  void operator()(SUNMatrix m) const noexcept { SUNMatDestroy(m); }
};
struct VectorFree {
  void operator()(N_Vector v) const noexcept { N_VDestroy(v); }
};
struct SolverFree {
  void operator()(SUNLinearSolver s) const noexcept { SUNLinSolFree(s); }
};
using Matrix = std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatrixFree>;
using Vector = std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorFree>;
using Solver = std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, SolverFree>;

class LapackBandSolver : public ::testing::Test {
 protected:
  LapackBandSolver() {
    SUNContext c = nullptr;
    SUNContext_Create(nullptr, &c);
    ctx_.reset(c);
  }
  SUNContext ctx() const { return ctx_.get(); }
  Matrix band(long n, long mu, long ml) const { return Matrix(SUNBandMatrix(n, mu, ml, ctx())); }
  Vector vec(long n) const { return Vector(N_VNew_Serial(n, ctx())); }

 private:
  std::unique_ptr<std::remove_pointer_t<SUNContext>, ContextFree> ctx_;
};

// A(i, j) for the band entries of column j only (the fill-in rows above stay as they are).
template <class F>
void fill_band(SUNMatrix a, F value) {
  const long n = SUNBandMatrix_Columns(a), mu = SUNBandMatrix_UpperBandwidth(a),
             ml = SUNBandMatrix_LowerBandwidth(a);
  for (long j = 0; j < n; ++j) {
    double* col = SUNBandMatrix_Column(a, j);  // points at the diagonal
    for (long i = std::max(0L, j - mu); i <= std::min(n - 1, j + ml); ++i) col[i - j] = value(i, j);
  }
}

enum class Fill { random, pivoting };  // pivoting: the first sub-diagonal dominates, so every column swaps

void fill(SUNMatrix a, Fill kind, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  fill_band(a, [&](long i, long j) { return u(rng) + (kind == Fill::pivoting && i == j + 1 ? 4.0 : 0.0); });
}

std::vector<double> values(N_Vector v) {
  const double* d = N_VGetArrayPointer(v);
  return std::vector<double>(d, d + N_VGetLength(v));
}

double max_abs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::fabs(x));
  return m;
}

// ‖A x − b‖∞ / (‖A‖∞ ‖x‖∞): the backward error of a solve, ~ 1e-16 for a stable LU.
double backward_error(SUNMatrix a, N_Vector x, N_Vector b, SUNContext ctx) {
  const long n = N_VGetLength(x);
  Vector ax(N_VNew_Serial(n, ctx));
  SUNMatMatvec(a, x, ax.get());
  double r = 0.0, norm_a = 0.0;
  const double* axd = N_VGetArrayPointer(ax.get());
  const double* bd = N_VGetArrayPointer(b);
  for (long i = 0; i < n; ++i) r = std::max(r, std::fabs(axd[i] - bd[i]));
  for (long i = 0; i < n; ++i) {  // row sums of |A| over the band
    double s = 0.0;
    for (long j = std::max(0L, i - SUNBandMatrix_LowerBandwidth(a));
         j <= std::min(n - 1, i + SUNBandMatrix_UpperBandwidth(a)); ++j)
      s += std::fabs(SUNBandMatrix_Column(a, j)[i - j]);
    norm_a = std::max(norm_a, s);
  }
  return r / (norm_a * max_abs(values(x)));
}

struct Shape {
  long n, mu, ml;
};

TEST_F(LapackBandSolver, FactorsAndSolvesLikeSundialsBand) {
  const Shape shapes[] = {{1, 0, 0}, {2, 1, 1}, {3, 2, 2}, {5, 0, 4}, {5, 4, 0},  {7, 1, 3},
                          {7, 3, 1}, {40, 2, 5}, {40, 5, 2}, {60, 1, 8}, {450, 8, 8}};
  unsigned seed = 1;
  for (const Shape& s : shapes) {
    for (Fill kind : {Fill::random, Fill::pivoting}) {
      SCOPED_TRACE(testing::Message() << "n " << s.n << " mu " << s.mu << " ml " << s.ml
                                      << (kind == Fill::pivoting ? " pivoting" : " random"));
      Matrix a0 = band(s.n, s.mu, s.ml), al = band(s.n, s.mu, s.ml), as = band(s.n, s.mu, s.ml);
      fill(a0.get(), kind, ++seed);
      ASSERT_EQ(SUNMatCopy(a0.get(), al.get()), 0);
      ASSERT_EQ(SUNMatCopy(a0.get(), as.get()), 0);
      Vector b = vec(s.n), xl = vec(s.n), xs = vec(s.n);
      Solver lapack(make_lapack_band_solver(b.get(), al.get(), ctx()));
      Solver sundials(SUNLinSol_Band(b.get(), as.get(), ctx()));
      ASSERT_TRUE(lapack);
      ASSERT_EQ(SUNLinSolInitialize(lapack.get()), SUNLS_SUCCESS);
      ASSERT_EQ(SUNLinSolInitialize(sundials.get()), SUNLS_SUCCESS);
      ASSERT_EQ(SUNLinSolSetup(lapack.get(), al.get()), SUNLS_SUCCESS);
      ASSERT_EQ(SUNLinSolSetup(sundials.get(), as.get()), SUNLS_SUCCESS);
      EXPECT_EQ(SUNLinSolLastFlag(lapack.get()), 0);
      // Two right-hand sides on one factorisation, as CVODE's Newton iterations do.
      for (int rhs = 0; rhs < 2; ++rhs) {
        double* bd = N_VGetArrayPointer(b.get());
        for (long i = 0; i < s.n; ++i) bd[i] = std::sin(1.0 + static_cast<double>(i + 7 * rhs));
        const std::vector<double> b_before = values(b.get());
        ASSERT_EQ(SUNLinSolSolve(lapack.get(), al.get(), xl.get(), b.get(), 0.0), SUNLS_SUCCESS);
        ASSERT_EQ(SUNLinSolSolve(sundials.get(), as.get(), xs.get(), b.get(), 0.0), SUNLS_SUCCESS);
        EXPECT_EQ(values(b.get()), b_before);  // b is input only: the solve works in x
        EXPECT_LT(backward_error(a0.get(), xl.get(), b.get(), ctx()), 1e-14);
        EXPECT_LT(backward_error(a0.get(), xs.get(), b.get(), ctx()), 1e-14);
        const std::vector<double> vl = values(xl.get()), vs = values(xs.get());
        double diff = 0.0;
        for (long i = 0; i < s.n; ++i) diff = std::max(diff, std::fabs(vl[i] - vs[i]));
        EXPECT_LE(diff, 1e-10 * max_abs(vs));
      }
    }
  }
}

TEST_F(LapackBandSolver, RefactorsOverItsOwnFactors) {
  // CVODE factors the same matrix object again and again; after an LU the fill-in rows hold U's entries.
  // dgbtrf zeroes them before use, so what they held must not matter: the second factorisation of new values
  // gives the same solution, bit for bit, as a fresh matrix with the same values.
  const long n = 50, mu = 2, ml = 3;
  Matrix a = band(n, mu, ml), fresh = band(n, mu, ml);
  Vector b = vec(n), x = vec(n), x_fresh = vec(n);
  N_VConst(1.0, b.get());
  Solver s(make_lapack_band_solver(b.get(), a.get(), ctx()));
  Solver s_fresh(make_lapack_band_solver(b.get(), fresh.get(), ctx()));
  ASSERT_TRUE(s && s_fresh);
  fill(a.get(), Fill::pivoting, 11);
  ASSERT_EQ(SUNLinSolSetup(s.get(), a.get()), SUNLS_SUCCESS);
  fill(a.get(), Fill::random, 12);  // the band only: the fill-in rows keep the first LU's entries
  SUNMatZero(fresh.get());
  fill(fresh.get(), Fill::random, 12);
  ASSERT_EQ(SUNLinSolSetup(s.get(), a.get()), SUNLS_SUCCESS);
  ASSERT_EQ(SUNLinSolSetup(s_fresh.get(), fresh.get()), SUNLS_SUCCESS);
  ASSERT_EQ(SUNLinSolSolve(s.get(), a.get(), x.get(), b.get(), 0.0), SUNLS_SUCCESS);
  ASSERT_EQ(SUNLinSolSolve(s_fresh.get(), fresh.get(), x_fresh.get(), b.get(), 0.0), SUNLS_SUCCESS);
  EXPECT_EQ(values(x.get()), values(x_fresh.get()));
}

TEST_F(LapackBandSolver, SingularMatrixIsARecoverableFailure) {
  const long n = 6, mu = 1, ml = 2;
  Matrix al = band(n, mu, ml), as = band(n, mu, ml);
  Vector y = vec(n);
  Solver lapack(make_lapack_band_solver(y.get(), al.get(), ctx()));
  Solver sundials(SUNLinSol_Band(y.get(), as.get(), ctx()));
  ASSERT_TRUE(lapack);
  static_assert(SUNLS_LUFACT_FAIL > 0, "CVODE treats a positive set-up flag as recoverable");
  // Column 3 is zero: the first zero pivot is U(3, 3), reported 1-based as column 4 by both.
  for (SUNMatrix a : {al.get(), as.get()})
    fill_band(a, [](long i, long j) { return j == 3 ? 0.0 : (i == j ? 2.0 : 0.5); });
  EXPECT_EQ(SUNLinSolSetup(lapack.get(), al.get()), SUNLS_LUFACT_FAIL);
  EXPECT_EQ(SUNLinSolSetup(sundials.get(), as.get()), SUNLS_LUFACT_FAIL);
  EXPECT_EQ(SUNLinSolLastFlag(lapack.get()), 4);
  EXPECT_EQ(SUNLinSolLastFlag(sundials.get()), 4);
  // All zero: column 1.
  SUNMatZero(al.get());
  EXPECT_EQ(SUNLinSolSetup(lapack.get(), al.get()), SUNLS_LUFACT_FAIL);
  EXPECT_EQ(SUNLinSolLastFlag(lapack.get()), 1);
  // A failed factorisation leaves the solver usable: CVODE retries with a smaller step, i.e. a new matrix.
  fill(al.get(), Fill::random, 5);
  EXPECT_EQ(SUNLinSolSetup(lapack.get(), al.get()), SUNLS_SUCCESS);
  EXPECT_EQ(SUNLinSolLastFlag(lapack.get()), 0);
}

TEST_F(LapackBandSolver, DescribesItselfAsADirectCustomSolver) {
  Matrix a = band(10, 2, 3);
  Vector y = vec(10);
  Solver s(make_lapack_band_solver(y.get(), a.get(), ctx()));
  ASSERT_TRUE(s);
  EXPECT_EQ(SUNLinSolGetType(s.get()), SUNLINEARSOLVER_DIRECT);  // CVODE then requires and uses the matrix
  EXPECT_EQ(SUNLinSolGetID(s.get()), SUNLINEARSOLVER_CUSTOM);
  EXPECT_EQ(SUNLinSolInitialize(s.get()), SUNLS_SUCCESS);
  EXPECT_EQ(SUNLinSolLastFlag(s.get()), SUNLS_SUCCESS);
  long lenrw = -1, leniw = -1;
  EXPECT_EQ(SUNLinSolSpace(s.get(), &lenrw, &leniw), SUNLS_SUCCESS);
  EXPECT_EQ(lenrw, 10);  // the reciprocal pivots
  EXPECT_EQ(leniw, 14);  // the pivots and the four shape integers
}

TEST_F(LapackBandSolver, RefusesWhatItCannotFactor) {
  Matrix a = band(10, 2, 3);
  Vector y10 = vec(10), y9 = vec(9);
  EXPECT_EQ(make_lapack_band_solver(y9.get(), a.get(), ctx()), nullptr);  // vector of another length
  EXPECT_EQ(make_lapack_band_solver(nullptr, a.get(), ctx()), nullptr);
  EXPECT_EQ(make_lapack_band_solver(y10.get(), nullptr, ctx()), nullptr);
  // Band storage without room for the LU's fill-in (stored upper bandwidth mu, not mu + ml).
  Matrix narrow(SUNBandMatrixStorage(10, 2, 3, 2, ctx()));
  ASSERT_TRUE(narrow);
  EXPECT_EQ(make_lapack_band_solver(y10.get(), narrow.get(), ctx()), nullptr);
}

TEST_F(LapackBandSolver, SetupAndSolveRefuseAMatrixOfAnotherShape) {
  Matrix a = band(10, 2, 3), other = band(10, 3, 2);
  Vector y = vec(10), x = vec(10);
  Solver s(make_lapack_band_solver(y.get(), a.get(), ctx()));
  ASSERT_TRUE(s);
  static_assert(SUNLS_ILL_INPUT < 0, "unrecoverable: CVODE stops with CV_LSETUP_FAIL");
  EXPECT_EQ(SUNLinSolSetup(s.get(), other.get()), SUNLS_ILL_INPUT);
  EXPECT_EQ(SUNLinSolSolve(s.get(), other.get(), x.get(), y.get(), 0.0), SUNLS_ILL_INPUT);
  EXPECT_EQ(SUNLinSolSetup(s.get(), nullptr), SUNLS_ILL_INPUT);
}

TEST(LapackBandFits, IntegerLimits) {
  EXPECT_TRUE(lapack_band_fits(1, 0, 0));
  EXPECT_TRUE(lapack_band_fits(600, 8, 8));
  EXPECT_TRUE(lapack_band_fits(INT_MAX, 0, 0));       // n · LDAB = INT_MAX exactly
  EXPECT_FALSE(lapack_band_fits(INT_MAX, 1, 0));      // n · LDAB = 2·INT_MAX
  EXPECT_FALSE(lapack_band_fits(100'000'000, 8, 8));  // 2.5e9 entries
  EXPECT_TRUE(lapack_band_fits(80'000'000, 8, 8));    // 2.0e9
  EXPECT_FALSE(lapack_band_fits(static_cast<long long>(INT_MAX) + 1, 0, 0));
  EXPECT_FALSE(lapack_band_fits(0, 0, 0));
  EXPECT_FALSE(lapack_band_fits(5, 5, 0));  // bandwidth ≥ n
  EXPECT_FALSE(lapack_band_fits(5, 0, -1));
}

}  // namespace
}  // namespace stc::sim

// LAPACK itself, to check band_lu_solve against it (gfortran's hidden CHARACTER length as a trailing size_t).
extern "C" {
void dgbtrf_(const int* m, const int* n, const int* kl, const int* ku, double* ab, const int* ldab, int* ipiv,
             int* info);
void dgbtrs_(const char* trans, const int* n, const int* kl, const int* ku, const int* nrhs, const double* ab,
             const int* ldab, const int* ipiv, double* b, const int* ldb, int* info, std::size_t trans_len);
}

namespace stc::sim {
namespace {

/// max_i |(A x − b)_i| / (‖A‖∞ ‖x‖∞ + ‖b‖∞): the normwise backward error of x for the band matrix in `ab`
/// (dgbtrf's input layout, before the factorisation).
double backward_error(int n, int kl, int ku, const std::vector<double>& ab, int ldab, const std::vector<double>& x,
                      const std::vector<double>& b) {
  double r_max = 0.0, a_norm = 0.0, x_norm = 0.0, b_norm = 0.0;
  for (int i = 0; i < n; ++i) {
    double r = -b[static_cast<std::size_t>(i)], row = 0.0;
    for (int j = std::max(0, i - kl); j <= std::min(n - 1, i + ku); ++j) {
      const double a = ab[static_cast<std::size_t>(j * ldab + kl + ku + i - j)];
      r += a * x[static_cast<std::size_t>(j)];
      row += std::fabs(a);
    }
    r_max = std::max(r_max, std::fabs(r));
    a_norm = std::max(a_norm, row);
    x_norm = std::max(x_norm, std::fabs(x[static_cast<std::size_t>(i)]));
    b_norm = std::max(b_norm, std::fabs(b[static_cast<std::size_t>(i)]));
  }
  return r_max / (a_norm * x_norm + b_norm);
}

TEST(BandLuSolve, SolvesAsWellAsLapacksDgbtrs) {
  // Random band matrices of the plant's shapes and others (kl ≠ ku, kl = 0, N small). Weak diagonals, so that
  // rows are interchanged; then diagonally dominant ones like CVODE's I − γJ. The solve on dgbtrf's factors
  // reorders dgbtrs' back substitution and multiplies by reciprocal pivots, so it may differ in the last bits:
  // its backward error must be as small as the library's (within 4×, or 8 n ε, both far below the 1e-3 of
  // any Newton iteration), and on the well-conditioned matrices its solution the library's to 1e-12.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int compared = 0;
  const double eps = std::numeric_limits<double>::epsilon();
  for (const double diagonal : {0.1, 4.0}) {
    for (auto [n, kl, ku] : {std::array<int, 3>{183, 8, 8}, {453, 8, 8}, {40, 3, 5}, {40, 5, 2}, {17, 0, 4},
                             {5, 4, 4}, {1, 0, 0}}) {
      const int ldab = 2 * kl + ku + 1;
      std::vector<double> a(static_cast<std::size_t>(ldab) * static_cast<std::size_t>(n), 0.0);
      for (int j = 0; j < n; ++j)
        for (int i = std::max(0, j - ku); i <= std::min(n - 1, j + kl); ++i)
          a[static_cast<std::size_t>(j * ldab + kl + ku + i - j)] = u(rng) + (i == j ? diagonal : 0.0);
      std::vector<double> ab = a;
      std::vector<int> ipiv(static_cast<std::size_t>(n));
      int info = 0;
      dgbtrf_(&n, &n, &kl, &ku, ab.data(), &ldab, ipiv.data(), &info);
      ASSERT_EQ(info, 0);
      std::vector<double> inv_diag(static_cast<std::size_t>(n));
      for (int j = 0; j < n; ++j) inv_diag[static_cast<std::size_t>(j)] = 1.0 / ab[static_cast<std::size_t>(j * ldab + kl + ku)];
      std::vector<double> b(static_cast<std::size_t>(n));
      for (auto& v : b) v = u(rng);
      std::vector<double> ours = b, lapack = b;
      const int nrhs = 1;
      dgbtrs_("N", &n, &kl, &ku, &nrhs, ab.data(), &ldab, ipiv.data(), lapack.data(), &n, &info, 1);
      ASSERT_EQ(info, 0);
      detail::band_lu_solve(n, kl, ku, ab.data(), ldab, ipiv.data(), inv_diag.data(), ours.data());
      const double be_ours = backward_error(n, kl, ku, a, ldab, ours, b);
      const double be_lapack = backward_error(n, kl, ku, a, ldab, lapack, b);
      EXPECT_LE(be_ours, std::max(4.0 * be_lapack, 8.0 * n * eps)) << "n " << n << " diagonal " << diagonal;
      if (diagonal > 1.0) {
        for (int i = 0; i < n; ++i) {
          const auto k = static_cast<std::size_t>(i);
          EXPECT_NEAR(ours[k], lapack[k], 1e-12 * (1.0 + std::fabs(lapack[k]))) << "n " << n << " row " << i;
          ++compared;
        }
      }
    }
  }
  EXPECT_GT(compared, 700);
}

}  // namespace
}  // namespace stc::sim
