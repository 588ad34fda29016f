// The LAPACK band solver behind CvodeIntegrator (LinearSolverKind::lapack_band). Modelled on SUNDIALS'
// src/sunlinsol/lapackband/sunlinsol_lapackband.c, which Debian does not build.
//
// Storage: SUNBandMatrix(n, mu, ml) keeps each column j as a contiguous slice of length
// ldim = smu + ml + 1, smu = mu + ml (the extra ml rows above the band are the LU's fill-in), starting at
// data + j·ldim, with A(i, j) at offset smu + i − j. LAPACK's band format for dgbtrf with KL = ml, KU = mu
// stores A(i, j) at AB(KL + KU + 1 + i − j, j) (1-based), i.e. at 0-based row KL + KU = smu, and needs
// LDAB ≥ 2·KL + KU + 1 = ldim. The two are the same array: pass data, LDAB = ldim, KL = ml, KU = mu (the
// original upper bandwidth, not smu — dgbtrf adds the KL fill-in diagonals itself, and zeroes them).
#include "sim/integrator/lapack_band_solver.hpp"

#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_band.h>

#include <algorithm>
#include <cstddef>
#include <cstdlib>
#include <limits>
#include <memory>
#include <utility>

// LAPACK's Fortran entry points (reference LAPACK / ATLAS / OpenBLAS, LP64: INTEGER is a 32-bit int).
extern "C" {
void dgbtrf_(const int* m, const int* n, const int* kl, const int* ku, double* ab, const int* ldab, int* ipiv,
             int* info);
}

namespace stc::sim::detail {

namespace {

constexpr long long kIntMax = std::numeric_limits<int>::max();

// The solver's state: the matrix shape it was made for, as LAPACK integers (checked once, at construction),
// the pivots of the latest factorisation and LAPACK's latest INFO. Plain malloc'd memory, like every other
// part of a SUNDIALS object: it is freed from SUNLinSolFree's C path, and it stays clear of any replacement
// of the global operator new (the integrator's allocation-counting test replaces it).
struct Content {
  int n;
  int kl;    // lower bandwidth ml
  int ku;    // upper bandwidth mu (not the stored smu)
  int ldab;  // SUNBandMatrix's ldim = 2·kl + ku + 1
  int* pivots;
  double* inv_diag;  // 1 / U(j, j) of the latest factorisation
  sunindextype last_flag;
};

void destroy(Content* c) noexcept {
  if (c == nullptr) return;
  std::free(c->pivots);
  std::free(c->inv_diag);
  std::free(c);
}

Content& content(SUNLinearSolver s) noexcept { return *static_cast<Content*>(s->content); }

// The matrix CVODE hands to setup/solve is the one the solver was made for; checked on every call because
// a mismatch would let LAPACK read and write out of bounds (four integer reads beside an O(n·kl·ldab) LU).
bool same_shape(const Content& c, SUNMatrix a) noexcept {
  return a != nullptr && SUNMatGetID(a) == SUNMATRIX_BAND && SUNBandMatrix_Columns(a) == c.n &&
         SUNBandMatrix_LowerBandwidth(a) == c.kl && SUNBandMatrix_UpperBandwidth(a) == c.ku &&
         SUNBandMatrix_LDim(a) == c.ldab;
}

SUNLinearSolver_Type get_type(SUNLinearSolver /*s*/) noexcept { return SUNLINEARSOLVER_DIRECT; }

// CUSTOM, not SUNLINEARSOLVER_LAPACKBAND: the content is ours, so nothing may take it for SUNDIALS' module.
SUNLinearSolver_ID get_id(SUNLinearSolver /*s*/) noexcept { return SUNLINEARSOLVER_CUSTOM; }

// Everything was allocated at construction.
int initialize(SUNLinearSolver s) noexcept {
  content(s).last_flag = SUNLS_SUCCESS;
  return SUNLS_SUCCESS;
}

int setup(SUNLinearSolver s, SUNMatrix a) noexcept {
  Content& c = content(s);
  if (!same_shape(c, a)) {
    c.last_flag = SUNLS_ILL_INPUT;
    return SUNLS_ILL_INPUT;
  }
  int info = 0;
  dgbtrf_(&c.n, &c.n, &c.kl, &c.ku, SUNBandMatrix_Data(a), &c.ldab, c.pivots, &info);
  c.last_flag = info;
  // info = k > 0: U(k, k) is exactly zero (the factorisation is complete, but a solve would divide by 0).
  // For CVODE's Newton matrix I − γJ that is a property of the step size, so report it as recoverable: CVODE
  // counts a convergence failure, cuts h and sets the matrix up again — as with SUNDIALS' own band LU.
  if (info > 0) return SUNLS_LUFACT_FAIL;
  // info < 0: LAPACK rejected argument −info — a bug here, not a property of the matrix.
  if (info < 0) return SUNLS_PACKAGE_FAIL_UNREC;
  const double* ab = SUNBandMatrix_Data(a);
  const int kd = c.kl + c.ku;
  for (int j = 0; j < c.n; ++j) c.inv_diag[j] = 1.0 / ab[static_cast<std::ptrdiff_t>(j) * c.ldab + kd];
  return SUNLS_SUCCESS;
}

// dgbtrs("N")'s two triangular solves for one right-hand side on dgbtrf's factors. The forward one as reference
// LAPACK does it (row interchanges and the unit-lower multipliers column by column, as its DGER). The backward
// one by rows instead of DTBSV's columns, with the reciprocal pivots of the factorisation: each unknown is its
// row's dot product over the kl + ku diagonals times one reciprocal, the product with the unknown found just
// before added last. Its chain from one unknown to the next is then a multiply, a subtraction and a multiply,
// where the column form waits for a division and a store to the next column: on the plant's Newton matrix
// (183 unknowns, kl = ku = 8) this was the integrator's largest single cost. The result differs from dgbtrs
// only by rounding (tested: the same backward error).
}  // namespace

void band_lu_solve(int n, int kl, int ku, const double* ab, int ldab, const int* ipiv, const double* inv_diag,
                   double* b) noexcept {
  const int kd = kl + ku;  // the diagonal's row in each column of AB (0-based)
  if (kl > 0) {
    for (int j = 0; j < n - 1; ++j) {
      const int lm = std::min(kl, n - 1 - j);
      const int l = ipiv[j] - 1;  // LAPACK's pivots count from 1
      if (l != j) std::swap(b[l], b[j]);
      if (b[j] == 0.0) continue;
      const double temp = -1.0 * b[j];
      const double* col = ab + static_cast<std::ptrdiff_t>(j) * ldab + kd + 1;
      for (int i = 0; i < lm; ++i) b[j + 1 + i] += col[i] * temp;
    }
  }
  // U(i, k) sits at ab[k·ldab + kd + i − k] = ab[k·(ldab − 1) + kd + i].
  const std::ptrdiff_t stride = ldab - 1;
  for (int i = n - 1; i >= 0; --i) {
    const int k_end = std::min(n - 1, i + kd);
    const double* u = ab + kd + i;
    double far = 0.0;
    for (int k = k_end; k > i + 1; --k) far += u[static_cast<std::ptrdiff_t>(k) * stride] * b[k];
    double s = b[i] - far;
    if (i + 1 <= k_end) s -= u[static_cast<std::ptrdiff_t>(i + 1) * stride] * b[i + 1];
    b[i] = s * inv_diag[i];
  }
}

namespace {

int solve(SUNLinearSolver s, SUNMatrix a, N_Vector x, N_Vector b, sunrealtype /*tol: a direct solve*/) noexcept {
  Content& c = content(s);
  if (!same_shape(c, a) || x == nullptr || b == nullptr) {
    c.last_flag = SUNLS_ILL_INPUT;
    return SUNLS_ILL_INPUT;
  }
  N_VScale(1.0, b, x);  // the solve overwrites its right-hand side with the solution
  double* xd = N_VGetArrayPointer(x);
  if (xd == nullptr) {
    c.last_flag = SUNLS_MEM_FAIL;
    return SUNLS_MEM_FAIL;
  }
  band_lu_solve(c.n, c.kl, c.ku, SUNBandMatrix_Data(a), c.ldab, c.pivots, c.inv_diag, xd);
  c.last_flag = 0;
  return SUNLS_SUCCESS;  // the shape was checked; a solve with valid factors cannot fail
}

sunindextype last_flag(SUNLinearSolver s) noexcept { return content(s).last_flag; }

// Workspace in SUNDIALS' units: the reciprocal pivots as reals (the LU lives in the matrix), the pivots plus the
// shape as integers.
int space(SUNLinearSolver s, long int* lenrw, long int* leniw) noexcept {
  *lenrw = static_cast<long int>(content(s).n);
  *leniw = 4 + static_cast<long int>(content(s).n);
  return SUNLS_SUCCESS;
}

int free_solver(SUNLinearSolver s) noexcept {
  if (s == nullptr) return SUNLS_SUCCESS;
  destroy(static_cast<Content*>(s->content));
  s->content = nullptr;
  SUNLinSolFreeEmpty(s);  // the ops table and the object, allocated by SUNLinSolNewEmpty
  return SUNLS_SUCCESS;
}

// The columns of `a` are one contiguous array of stride ldim from SUNBandMatrix_Data (LAPACK sees only the
// base pointer). True of every SUNBandMatrix; checked once so that a future storage change fails loudly.
bool contiguous(SUNMatrix a, sunindextype n, sunindextype ldim) noexcept {
  const double* data = SUNBandMatrix_Data(a);
  double* const* cols = SUNBandMatrix_Cols(a);
  if (data == nullptr || cols == nullptr) return false;
  for (sunindextype j = 0; j < n; ++j)
    if (cols[j] != data + j * ldim) return false;
  return true;
}

}  // namespace

bool lapack_band_fits(long long n, long long mu, long long ml) noexcept {
  if (n < 1 || mu < 0 || ml < 0 || mu >= n || ml >= n || n > kIntMax) return false;
  const long long ldab = mu + 2 * ml + 1;  // < 3n ≤ 3·INT_MAX: no overflow
  return ldab <= kIntMax && n * ldab <= kIntMax;  // n·ldab < 3·INT_MAX²  < LLONG_MAX
}

SUNLinearSolver make_lapack_band_solver(N_Vector y, SUNMatrix a, SUNContext ctx) noexcept {
  if (y == nullptr || a == nullptr || SUNMatGetID(a) != SUNMATRIX_BAND) return nullptr;
  if (N_VGetVectorID(y) != SUNDIALS_NVEC_SERIAL) return nullptr;  // the solve needs the whole vector in memory
  const sunindextype n = SUNBandMatrix_Columns(a);
  const sunindextype mu = SUNBandMatrix_UpperBandwidth(a), ml = SUNBandMatrix_LowerBandwidth(a);
  const sunindextype ldim = SUNBandMatrix_LDim(a);
  if (SUNBandMatrix_Rows(a) != n || N_VGetLength(y) != n) return nullptr;
  if (!lapack_band_fits(n, mu, ml)) return nullptr;
  // LAPACK's layout needs the ml fill-in diagonals stored above the band: smu = mu + ml, ldim = 2·ml + mu + 1
  // (SUNBandMatrixStorage can make a matrix with less; SUNBandMatrix never does).
  if (SUNBandMatrix_StoredUpperBandwidth(a) != mu + ml || ldim != 2 * ml + mu + 1) return nullptr;
  if (!contiguous(a, n, ldim)) return nullptr;

  struct Destroy {
    void operator()(Content* p) const noexcept { destroy(p); }
  };
  std::unique_ptr<Content, Destroy> c(static_cast<Content*>(std::malloc(sizeof(Content))));
  if (!c) return nullptr;
  // All four fit an int: lapack_band_fits.
  *c = Content{static_cast<int>(n), static_cast<int>(ml), static_cast<int>(mu), static_cast<int>(ldim), nullptr,
               nullptr, SUNLS_SUCCESS};
  c->pivots = static_cast<int*>(std::malloc(static_cast<std::size_t>(n) * sizeof(int)));
  c->inv_diag = static_cast<double*>(std::malloc(static_cast<std::size_t>(n) * sizeof(double)));
  if (c->pivots == nullptr || c->inv_diag == nullptr) return nullptr;

  SUNLinearSolver s = SUNLinSolNewEmpty(ctx);
  if (s == nullptr) return nullptr;
  s->ops->gettype = get_type;
  s->ops->getid = get_id;
  s->ops->initialize = initialize;
  s->ops->setup = setup;
  s->ops->solve = solve;
  s->ops->lastflag = last_flag;
  s->ops->space = space;
  s->ops->free = free_solver;  // before the content: SUNLinSolFree without it would free() only the struct
  s->content = c.release();
  return s;
}

}  // namespace stc::sim::detail
