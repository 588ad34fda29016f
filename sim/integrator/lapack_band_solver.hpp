#pragma once
// A SUNDIALS band linear solver (SUNLinearSolver) that factors with LAPACK's dgbtrf and solves on its factors
// with band_lu_solve (dgbtrs' solves without its per-column BLAS calls, the back substitution by rows).
// Internal to sim/integrator (it names SUNDIALS types); cvode_integrator.cpp is its only user.
//
// Why: Debian 12's libsundials 6.4.1 is built without optimisation and without its own LAPACK band module,
// and its band LU (SUNDlsMat_bandGBTRF/GBTRS) was ~half of the plant's instructions. This solver works on
// the same SUNBandMatrix storage, so CVODE, the difference-quotient Jacobian and the matrix set-up are
// untouched: only the factorisation and the triangular solves change hands.
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>
#include <sundials/sundials_nvector.h>

namespace stc::sim::detail {

/// Whether an n × n band matrix with half-bandwidths mu, ml (SUNBandMatrix's storage: leading dimension
/// mu + 2·ml + 1) is within the LAPACK path's limits: LAPACK's INTEGER is 32-bit, so n, the leading
/// dimension and — conservatively, so that no index LAPACK or BLAS forms in INTEGER arithmetic can
/// overflow — the whole array's element count must fit an int (2³¹ doubles: 16 GiB, far above any plant).
/// Expects 0 ≤ mu, ml < n.
bool lapack_band_fits(long long n, long long mu, long long ml) noexcept;

/// A direct linear solver for the band matrix `a` (SUNBandMatrix(n, mu, ml): stored upper bandwidth
/// mu + ml, columns contiguous) and serial vectors like `y`, for CVodeSetLinearSolver. Setup factors `a`
/// in place with partial pivoting (dgbtrf); an exactly singular matrix returns SUNLS_LUFACT_FAIL, which CVODE
/// treats as recoverable (it cuts the step and retries). Solve copies b into x and solves in x (band_lu_solve).
/// Returns nullptr, like SUNDIALS' own constructors, when `a` or `y` is of another kind or size, when the
/// matrix is outside lapack_band_fits(), or when memory runs out. Free with SUNLinSolFree.
SUNLinearSolver make_lapack_band_solver(N_Vector y, SUNMatrix a, SUNContext ctx) noexcept;

/// dgbtrs("N") for one right-hand side b (overwritten by the solution) on dgbtrf's factors `ab` (LDAB = ldab ≥
/// 2·kl + ku + 1), its 1-based pivots and inv_diag[j] = 1 / U(j, j): the same solution to rounding (its
/// backward error is tested against the library's), without two BLAS calls per column (Debian's BLAS runs them
/// through generic kernels, 4× slower at the plant's bandwidth) and with the back substitution by rows.
void band_lu_solve(int n, int kl, int ku, const double* ab, int ldab, const int* ipiv, const double* inv_diag,
                   double* b) noexcept;

}  // namespace stc::sim::detail
