#pragma once
// Analytic tangent of the PMB force (pmb_kernels.hpp): d f / d y for each bond, emitted per point
// row to a sink. No Trilinos, no allocation.
//
// One directed bond b = (i, j) carries F = g Y with Y = y_j - y_i, L = |Y|, z = |xi|,
// g = (1-d) c/2 (1/z - 1/L) (half the pair force, as in pmb::force). Its derivative is
//   A = dF/dY = g I + (1-d) c/2 (1/L) M M^T,  M = Y / L,
// and dY/dy_j = I, dY/dy_i = -I. The kernel adds F V_j to f_i and -F V_i to f_j, so
//   row i: [col i] -V_j A, [col j] +V_j A;   row j: [col i] +V_i A, [col j] -V_i A.
// A bond of zero deformed length has no force and no tangent (as pmb::force).
#include "materials/elastic_bond_based/pmb_kernels.hpp"

#include <cmath>

namespace kerf::pmb {

// `Sink` has add(int row, int ncols, const int* cols, const double* vals) with vals 3 x 6
// row-major for the two column points {i, j}.
template <class Sink>
void tangent(int begin, int end, const int* offsets, const int* neighbors, const double* x, const double* y,
             const double* volume, const float* bond_damage, const double* horizon, double bulk, Sink& sink) {
  for (int i = begin; i < end; ++i) {
    const double c = micromodulus(bulk, horizon[i]);
    const double vi = volume[i];
    for (int b = offsets[i]; b < offsets[i + 1]; ++b) {
      const int j = neighbors[b];
      const double dx = x[3 * j] - x[3 * i], dy = x[3 * j + 1] - x[3 * i + 1], dz = x[3 * j + 2] - x[3 * i + 2];
      const double z = std::sqrt(dx * dx + dy * dy + dz * dz);
      const double Y[3] = {y[3 * j] - y[3 * i], y[3 * j + 1] - y[3 * i + 1], y[3 * j + 2] - y[3 * i + 2]};
      const double L = std::sqrt(Y[0] * Y[0] + Y[1] * Y[1] + Y[2] * Y[2]);
      if (!(L > 0.0)) continue;
      const double half_c = 0.5 * (bond_damage ? 1.0 - bond_damage[b] : 1.0) * c;
      const double g = half_c * (1.0 / z - 1.0 / L), h = half_c / L;
      const double M[3] = {Y[0] / L, Y[1] / L, Y[2] / L};
      double A[3][3];
      for (int r = 0; r < 3; ++r)
        for (int s = 0; s < 3; ++s) A[r][s] = (r == s ? g : 0.0) + h * M[r] * M[s];
      const double vj = volume[j];
      const int cols[2] = {i, j};
      double row_i[18], row_j[18];
      for (int r = 0; r < 3; ++r)
        for (int s = 0; s < 3; ++s) {
          row_i[6 * r + s] = -vj * A[r][s];
          row_i[6 * r + 3 + s] = vj * A[r][s];
          row_j[6 * r + s] = vi * A[r][s];
          row_j[6 * r + 3 + s] = -vi * A[r][s];
        }
      sink.add(i, 2, cols, row_i);
      sink.add(j, 2, cols, row_j);
    }
  }
}

// The bond's 3 x 3 block A = dF/dY (see above); false for a bond of zero deformed length.
inline bool bond_tangent(const double* x, const double* y, int i, int j, double half_c, double A[3][3]) {
  const double dx = x[3 * j] - x[3 * i], dy = x[3 * j + 1] - x[3 * i + 1], dz = x[3 * j + 2] - x[3 * i + 2];
  const double z = std::sqrt(dx * dx + dy * dy + dz * dz);
  const double Y[3] = {y[3 * j] - y[3 * i], y[3 * j + 1] - y[3 * i + 1], y[3 * j + 2] - y[3 * i + 2]};
  const double L = std::sqrt(Y[0] * Y[0] + Y[1] * Y[1] + Y[2] * Y[2]);
  if (!(L > 0.0)) return false;
  const double g = half_c * (1.0 / z - 1.0 / L), h = half_c / L;
  const double M[3] = {Y[0] / L, Y[1] / L, Y[2] / L};
  for (int r = 0; r < 3; ++r)
    for (int s = 0; s < 3; ++s) A[r][s] = (r == s ? g : 0.0) + h * M[r] * M[s];
  return true;
}

// Matrix-free: out += (d f / d y) w, i.e. per bond dF = A (w_j - w_i), out_i += V_j dF,
// out_j -= V_i dF.
inline void tangent_apply(int begin, int end, const int* offsets, const int* neighbors, const double* x,
                          const double* y, const double* volume, const float* bond_damage, const double* horizon,
                          double bulk, const double* w, double* out) {
  for (int i = begin; i < end; ++i) {
    const double c = micromodulus(bulk, horizon[i]);
    for (int b = offsets[i]; b < offsets[i + 1]; ++b) {
      const int j = neighbors[b];
      double A[3][3];
      if (!bond_tangent(x, y, i, j, 0.5 * (bond_damage ? 1.0 - bond_damage[b] : 1.0) * c, A)) continue;
      const double dw[3] = {w[3 * j] - w[3 * i], w[3 * j + 1] - w[3 * i + 1], w[3 * j + 2] - w[3 * i + 2]};
      for (int r = 0; r < 3; ++r) {
        const double dF = A[r][0] * dw[0] + A[r][1] * dw[1] + A[r][2] * dw[2];
        out[3 * i + r] += volume[j] * dF;
        out[3 * j + r] -= volume[i] * dF;
      }
    }
  }
}

// The 3 x 3 diagonal blocks of d f / d y: row i gets -V_j A, row j gets -V_i A (9 per point).
inline void tangent_diagonal(int begin, int end, const int* offsets, const int* neighbors, const double* x,
                             const double* y, const double* volume, const float* bond_damage, const double* horizon,
                             double bulk, double* diagonal) {
  for (int i = begin; i < end; ++i) {
    const double c = micromodulus(bulk, horizon[i]);
    for (int b = offsets[i]; b < offsets[i + 1]; ++b) {
      const int j = neighbors[b];
      double A[3][3];
      if (!bond_tangent(x, y, i, j, 0.5 * (bond_damage ? 1.0 - bond_damage[b] : 1.0) * c, A)) continue;
      for (int r = 0; r < 3; ++r)
        for (int s = 0; s < 3; ++s) {
          diagonal[9 * i + 3 * r + s] -= volume[j] * A[r][s];
          diagonal[9 * j + 3 * r + s] -= volume[i] * A[r][s];
        }
    }
  }
}

}  // namespace kerf::pmb
