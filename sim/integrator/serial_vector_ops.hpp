#pragma once
// SUNDIALS' serial N_Vector operations, compiled with this project's optimisation. Debian 12 builds
// libsundials without it (-O0: every element spilled to the stack), which made the vector kernels of each
// CVODE step (linear sums, scalings, the WRMS norm, the dense output's linear combination) a fifth of the
// plant's run time. These are the same kernels with the same case analysis and the same operation order per
// element as SUNDIALS 6.4's nvector_serial.c, so the results are bit for bit the library's (tested); only
// the compiled code differs. Installed on a serial vector's ops table before CVodeInit, they reach every
// vector CVODE clones from it.
#include <nvector/nvector_serial.h>

namespace stc::sim::detail {

/// Replaces the hot operations of `v` (a serial N_Vector) by the optimised ones; the rest stay SUNDIALS'.
void install_serial_vector_ops(N_Vector v);

}  // namespace stc::sim::detail
