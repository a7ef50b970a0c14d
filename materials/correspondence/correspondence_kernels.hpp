#pragma once
// Correspondence (non-ordinary state-based) kinematics and force state on raw arrays (Silling et
// al. 2007, J. Elasticity 88:151, section 18): the groundwork of issue 6's materials. No material
// is registered on these yet; tests/correspondence_test.cpp checks them on patch tests.
//
//   shape tensor        K_i = sum_j omega (1 - d) xi (x) xi V_j
//   deformation grad.   F_i = (sum_j omega (1 - d) Y (x) xi V_j) K_i^-1,   Y = y_j - y_i
//   force state         T_ij = omega (1 - d) P_i K_i^-1 xi   (P the first Piola-Kirchhoff stress);
//                       the pair force density on i is (T_ij - T_ji) V_j.
//   hourglass force     (Littlewood's, Peridigm's `Hourglass Coefficient` C): see
//                       add_hourglass_force.
// Matrices are 3x3 row-major (9 doubles per point). `bond_damage` may be null.
#include <cmath>

namespace kerf::correspondence {

// Inverse of a 3x3 matrix; returns the determinant (0 leaves `inv` unset: singular).
inline double invert3(const double* a, double* inv) {
  const double c00 = a[4] * a[8] - a[5] * a[7], c01 = a[5] * a[6] - a[3] * a[8], c02 = a[3] * a[7] - a[4] * a[6];
  const double det = a[0] * c00 + a[1] * c01 + a[2] * c02;
  if (det == 0.0 || !std::isfinite(det)) return 0.0;
  const double s = 1.0 / det;
  inv[0] = c00 * s, inv[1] = (a[2] * a[7] - a[1] * a[8]) * s, inv[2] = (a[1] * a[5] - a[2] * a[4]) * s;
  inv[3] = c01 * s, inv[4] = (a[0] * a[8] - a[2] * a[6]) * s, inv[5] = (a[2] * a[3] - a[0] * a[5]) * s;
  inv[6] = c02 * s, inv[7] = (a[1] * a[6] - a[0] * a[7]) * s, inv[8] = (a[0] * a[4] - a[1] * a[3]) * s;
  return det;
}

inline void mul3(const double* a, const double* b, double* c) {
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) c[3 * r + k] = a[3 * r] * b[k] + a[3 * r + 1] * b[3 + k] + a[3 * r + 2] * b[6 + k];
}

// K_i^-1 and F_i for owned points [begin, end). Returns the number of points whose shape tensor
// is singular (too few surviving bonds): their K^-1 and F are set to zero (such a point carries no
// correspondence force; the caller decides how to release it).
template <class Omega>
int kinematics(int begin, int end, const int* offsets, const int* neighbors, const double* x, const double* y,
               const double* volume, const double* horizon, const float* bond_damage, const Omega& omega,
               double* k_inverse, double* deformation_gradient) {
  int singular = 0;
  for (int i = begin; i < end; ++i) {
    double K[9] = {0}, N[9] = {0};
    for (int b = offsets[i]; b < offsets[i + 1]; ++b) {
      const int j = neighbors[b];
      const double xi[3] = {x[3 * j] - x[3 * i], x[3 * j + 1] - x[3 * i + 1], x[3 * j + 2] - x[3 * i + 2]};
      const double Y[3] = {y[3 * j] - y[3 * i], y[3 * j + 1] - y[3 * i + 1], y[3 * j + 2] - y[3 * i + 2]};
      const double w = omega(std::sqrt(xi[0] * xi[0] + xi[1] * xi[1] + xi[2] * xi[2]), horizon[i]) *
                       (bond_damage ? 1.0 - bond_damage[b] : 1.0) * volume[j];
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) K[3 * r + c] += w * xi[r] * xi[c], N[3 * r + c] += w * Y[r] * xi[c];
    }
    double* Ki = k_inverse + 9 * i;
    double* Fi = deformation_gradient + 9 * i;
    // A shape tensor this ill-conditioned (relative to its size) cannot be inverted meaningfully.
    double trace = K[0] + K[4] + K[8];
    if (!(trace > 0) || invert3(K, Ki) <= 1e-12 * trace * trace * trace) {
      for (int k = 0; k < 9; ++k) Ki[k] = Fi[k] = 0.0;
      ++singular;
      continue;
    }
    mul3(N, Ki, Fi);
  }
  return singular;
}

// Adds the force densities of the force state T_ij = omega (1-d) P_i K_i^-1 xi: +T V_j on i and
// -T V_i on j (owned and ghost j: the caller sums ghosts into their owners). `pk1` is P per point.
template <class Omega>
void add_force(int begin, int end, const int* offsets, const int* neighbors, const double* x, const double* volume,
               const double* horizon, const float* bond_damage, const Omega& omega, const double* pk1,
               const double* k_inverse, double* force) {
  for (int i = begin; i < end; ++i) {
    double A[9];  // P_i K_i^-1
    mul3(pk1 + 9 * i, k_inverse + 9 * i, A);
    for (int b = offsets[i]; b < offsets[i + 1]; ++b) {
      const int j = neighbors[b];
      const double xi[3] = {x[3 * j] - x[3 * i], x[3 * j + 1] - x[3 * i + 1], x[3 * j + 2] - x[3 * i + 2]};
      const double w = omega(std::sqrt(xi[0] * xi[0] + xi[1] * xi[1] + xi[2] * xi[2]), horizon[i]) *
                       (bond_damage ? 1.0 - bond_damage[b] : 1.0);
      for (int r = 0; r < 3; ++r) {
        const double t = w * (A[3 * r] * xi[0] + A[3 * r + 1] * xi[1] + A[3 * r + 2] * xi[2]);
        force[3 * i + r] += t * volume[j];
        force[3 * j + r] -= t * volume[i];
      }
    }
  }
}

// Littlewood's hourglass force (Peridigm's `Hourglass Coefficient` C): for each bond, the part of
// the affine prediction F xi that the deformed bond Y falls short of, along Y, is pushed back with
// a PMB-like stiffness c = 18 K / (pi delta^4):
//   h = C c ((F xi - Y) . Y/|Y|) / |xi|,   f_i -= h (Y/|Y|) V_j,   f_j += h (Y/|Y|) V_i
// (a bond shorter than F predicts pushes its points apart). Zero for every affine deformation
// (F xi = Y for every bond): it only resists non-uniform (zero-energy) modes.
inline void add_hourglass_force(int begin, int end, const int* offsets, const int* neighbors, const double* x,
                                const double* y, const double* volume, const double* horizon, const float* bond_damage,
                                const double* deformation_gradient, double bulk_modulus, double coefficient,
                                double* force) {
  for (int i = begin; i < end; ++i) {
    const double* F = deformation_gradient + 9 * i;
    const double d2 = horizon[i] * horizon[i];
    const double c = coefficient * 18.0 * bulk_modulus / (M_PI * d2 * d2);
    for (int b = offsets[i]; b < offsets[i + 1]; ++b) {
      const int j = neighbors[b];
      const double xi[3] = {x[3 * j] - x[3 * i], x[3 * j + 1] - x[3 * i + 1], x[3 * j + 2] - x[3 * i + 2]};
      const double Y[3] = {y[3 * j] - y[3 * i], y[3 * j + 1] - y[3 * i + 1], y[3 * j + 2] - y[3 * i + 2]};
      const double len = std::sqrt(Y[0] * Y[0] + Y[1] * Y[1] + Y[2] * Y[2]);
      const double zeta = std::sqrt(xi[0] * xi[0] + xi[1] * xi[1] + xi[2] * xi[2]);
      if (len == 0.0 || zeta == 0.0) continue;
      double dot = 0;
      for (int r = 0; r < 3; ++r) dot += ((F[3 * r] * xi[0] + F[3 * r + 1] * xi[1] + F[3 * r + 2] * xi[2]) - Y[r]) * Y[r];
      const double h = c * (bond_damage ? 1.0 - bond_damage[b] : 1.0) * (dot / len) / zeta;
      for (int r = 0; r < 3; ++r) {
        force[3 * i + r] -= h * Y[r] / len * volume[j];
        force[3 * j + r] += h * Y[r] / len * volume[i];
      }
    }
  }
}

}  // namespace kerf::correspondence
