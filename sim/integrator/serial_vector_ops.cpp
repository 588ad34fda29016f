// The serial N_Vector kernels of sim/integrator/serial_vector_ops.hpp, each with SUNDIALS' case analysis and
// per-element operation order (sums in index order); install_serial_vector_ops() sets the twelve in an ops table.
#include "sim/integrator/serial_vector_ops.hpp"

#include <cmath>

namespace stc::sim::detail {
namespace {

// The element loops of nvector_serial.c; each writes z[i] from x[i], y[i] only, so z may alias x or y.
inline double* data(N_Vector v) { return NV_DATA_S(v); }
inline sunindextype length(N_Vector v) { return NV_LENGTH_S(v); }

void axpy(double a, N_Vector x, N_Vector y) {  // y <- a x + y
  const double* xd = data(x);
  double* yd = data(y);
  const sunindextype n = length(x);
  if (a == 1.0) {
    for (sunindextype i = 0; i < n; ++i) yd[i] += xd[i];
  } else if (a == -1.0) {
    for (sunindextype i = 0; i < n; ++i) yd[i] -= xd[i];
  } else {
    for (sunindextype i = 0; i < n; ++i) yd[i] += a * xd[i];
  }
}

void linear_sum(double a, N_Vector x, double b, N_Vector y, N_Vector z) {
  if (b == 1.0 && z == y) return axpy(a, x, y);
  if (a == 1.0 && z == x) return axpy(b, y, x);
  const sunindextype n = length(x);
  double* zd = data(z);
  if (a == 1.0 && b == 1.0) {
    const double *xd = data(x), *yd = data(y);
    for (sunindextype i = 0; i < n; ++i) zd[i] = xd[i] + yd[i];
    return;
  }
  if (bool test = (a == 1.0 && b == -1.0); test || (a == -1.0 && b == 1.0)) {  // z = v2 − v1
    const double* v1 = data(test ? y : x);
    const double* v2 = data(test ? x : y);
    for (sunindextype i = 0; i < n; ++i) zd[i] = v2[i] - v1[i];
    return;
  }
  if (bool test = (a == 1.0); test || b == 1.0) {  // z = c v1 + v2
    const double c = test ? b : a;
    const double* v1 = data(test ? y : x);
    const double* v2 = data(test ? x : y);
    for (sunindextype i = 0; i < n; ++i) zd[i] = c * v1[i] + v2[i];
    return;
  }
  if (bool test = (a == -1.0); test || b == -1.0) {  // z = c v1 − v2
    const double c = test ? b : a;
    const double* v1 = data(test ? y : x);
    const double* v2 = data(test ? x : y);
    for (sunindextype i = 0; i < n; ++i) zd[i] = c * v1[i] - v2[i];
    return;
  }
  const double *xd = data(x), *yd = data(y);
  if (a == b) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = a * (xd[i] + yd[i]);
    return;
  }
  if (a == -b) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = a * (xd[i] - yd[i]);
    return;
  }
  for (sunindextype i = 0; i < n; ++i) zd[i] = (a * xd[i]) + (b * yd[i]);
}

void constant(double c, N_Vector z) {
  double* zd = data(z);
  for (sunindextype i = 0, n = length(z); i < n; ++i) zd[i] = c;
}

void prod(N_Vector x, N_Vector y, N_Vector z) {
  const double *xd = data(x), *yd = data(y);
  double* zd = data(z);
  for (sunindextype i = 0, n = length(x); i < n; ++i) zd[i] = xd[i] * yd[i];
}

void div(N_Vector x, N_Vector y, N_Vector z) {
  const double *xd = data(x), *yd = data(y);
  double* zd = data(z);
  for (sunindextype i = 0, n = length(x); i < n; ++i) zd[i] = xd[i] / yd[i];
}

void scale(double c, N_Vector x, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  const sunindextype n = length(x);
  if (z == x) {
    for (sunindextype i = 0; i < n; ++i) zd[i] *= c;
  } else if (c == 1.0) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = xd[i];
  } else if (c == -1.0) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = -xd[i];
  } else {
    for (sunindextype i = 0; i < n; ++i) zd[i] = c * xd[i];
  }
}

void abs_value(N_Vector x, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  for (sunindextype i = 0, n = length(x); i < n; ++i) zd[i] = std::fabs(xd[i]);
}

void inv(N_Vector x, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  for (sunindextype i = 0, n = length(x); i < n; ++i) zd[i] = 1.0 / xd[i];
}

void add_const(N_Vector x, double b, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  for (sunindextype i = 0, n = length(x); i < n; ++i) zd[i] = xd[i] + b;
}

double max_norm(N_Vector x) {
  const double* xd = data(x);
  double m = 0.0;
  for (sunindextype i = 0, n = length(x); i < n; ++i)
    if (std::fabs(xd[i]) > m) m = std::fabs(xd[i]);
  return m;
}

double wrms_norm(N_Vector x, N_Vector w) {
  const double *xd = data(x), *wd = data(w);
  const sunindextype n = length(x);
  double sum = 0.0;  // in order: no reassociation (-ffp-contract=off, no -ffast-math)
  for (sunindextype i = 0; i < n; ++i) {
    const double p = xd[i] * wd[i];
    sum += p * p;
  }
  return std::sqrt(sum / static_cast<double>(n));
}

int linear_combination(int nvec, double* c, N_Vector* X, N_Vector z) {
  if (nvec < 1) return -1;
  if (nvec == 1) {
    scale(c[0], X[0], z);
    return 0;
  }
  if (nvec == 2) {
    linear_sum(c[0], X[0], c[1], X[1], z);
    return 0;
  }
  const sunindextype n = length(z);
  double* zd = data(z);
  if (X[0] == z && c[0] == 1.0) {
    for (int k = 1; k < nvec; ++k) {
      const double* xd = data(X[k]);
      for (sunindextype i = 0; i < n; ++i) zd[i] += c[k] * xd[i];
    }
    return 0;
  }
  if (X[0] == z) {
    for (sunindextype i = 0; i < n; ++i) zd[i] *= c[0];
  } else {
    const double* xd = data(X[0]);
    for (sunindextype i = 0; i < n; ++i) zd[i] = c[0] * xd[i];
  }
  for (int k = 1; k < nvec; ++k) {
    const double* xd = data(X[k]);
    for (sunindextype i = 0; i < n; ++i) zd[i] += c[k] * xd[i];
  }
  return 0;
}

int scale_add_multi(int nvec, double* a, N_Vector x, N_Vector* Y, N_Vector* Z) {
  if (nvec < 1) return -1;
  if (nvec == 1) {
    linear_sum(a[0], x, 1.0, Y[0], Z[0]);
    return 0;
  }
  const sunindextype n = length(x);
  const double* xd = data(x);
  for (int k = 0; k < nvec; ++k) {
    double* yd = data(Y[k]);
    if (Y == Z) {
      for (sunindextype i = 0; i < n; ++i) yd[i] += a[k] * xd[i];
    } else {
      double* zd = data(Z[k]);
      for (sunindextype i = 0; i < n; ++i) zd[i] = a[k] * xd[i] + yd[i];
    }
  }
  return 0;
}

}  // namespace

void install_serial_vector_ops(N_Vector v) {
  N_Vector_Ops ops = v->ops;
  ops->nvlinearsum = linear_sum;
  ops->nvconst = constant;
  ops->nvprod = prod;
  ops->nvdiv = div;
  ops->nvscale = scale;
  ops->nvabs = abs_value;
  ops->nvinv = inv;
  ops->nvaddconst = add_const;
  ops->nvmaxnorm = max_norm;
  ops->nvwrmsnorm = wrms_norm;
  ops->nvlinearcombination = linear_combination;
  ops->nvscaleaddmulti = scale_add_multi;
}

}  // namespace stc::sim::detail
