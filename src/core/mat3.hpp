#pragma once
// 3 x 3 matrices stored row-major in 9 doubles (XX XY XZ / YX YY YZ / ZX ZY ZZ, Peridigm's order).
// The small dense algebra of the correspondence materials and of the implicit solvers' 3 x 3
// block preconditioner.
#include <cmath>

namespace kerf::mat3 {

// inv = a^-1 by cofactors; returns det(a). A zero or non-finite determinant leaves `inv` unset.
inline double invert(const double* a, double* inv) {
  const double c00 = a[4] * a[8] - a[5] * a[7], c01 = a[5] * a[6] - a[3] * a[8], c02 = a[3] * a[7] - a[4] * a[6];
  const double det = a[0] * c00 + a[1] * c01 + a[2] * c02;
  if (det == 0.0 || !std::isfinite(det)) return det;
  const double s = 1.0 / det;
  inv[0] = c00 * s, inv[1] = (a[2] * a[7] - a[1] * a[8]) * s, inv[2] = (a[1] * a[5] - a[2] * a[4]) * s;
  inv[3] = c01 * s, inv[4] = (a[0] * a[8] - a[2] * a[6]) * s, inv[5] = (a[2] * a[3] - a[0] * a[5]) * s;
  inv[6] = c02 * s, inv[7] = (a[1] * a[6] - a[0] * a[7]) * s, inv[8] = (a[0] * a[4] - a[1] * a[3]) * s;
  return det;
}

inline double determinant(const double* a) {
  return a[0] * (a[4] * a[8] - a[5] * a[7]) + a[1] * (a[5] * a[6] - a[3] * a[8]) + a[2] * (a[3] * a[7] - a[4] * a[6]);
}

// c = a b (c must not alias a or b).
inline void mul(const double* a, const double* b, double* c) {
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) c[3 * r + k] = a[3 * r] * b[k] + a[3 * r + 1] * b[3 + k] + a[3 * r + 2] * b[6 + k];
}
// c = a b^T
inline void mul_bt(const double* a, const double* b, double* c) {
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) c[3 * r + k] = a[3 * r] * b[3 * k] + a[3 * r + 1] * b[3 * k + 1] + a[3 * r + 2] * b[3 * k + 2];
}
// c = a^T b
inline void mul_at(const double* a, const double* b, double* c) {
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) c[3 * r + k] = a[r] * b[k] + a[3 + r] * b[3 + k] + a[6 + r] * b[6 + k];
}
// out = a v
inline void apply(const double* a, const double* v, double* out) {
  for (int r = 0; r < 3; ++r) out[r] = a[3 * r] * v[0] + a[3 * r + 1] * v[1] + a[3 * r + 2] * v[2];
}

inline double trace(const double* a) { return a[0] + a[4] + a[8]; }
inline double contract(const double* a, const double* b) {  // a : b
  double s = 0;
  for (int k = 0; k < 9; ++k) s += a[k] * b[k];
  return s;
}
inline void identity(double* a) {
  for (int k = 0; k < 9; ++k) a[k] = (k % 4 == 0) ? 1.0 : 0.0;
}
// The deviatoric part of a: a - tr(a)/3 I.
inline void deviator(const double* a, double* dev) {
  const double m = trace(a) / 3.0;
  for (int k = 0; k < 9; ++k) dev[k] = a[k] - (k % 4 == 0 ? m : 0.0);
}

}  // namespace kerf::mat3
