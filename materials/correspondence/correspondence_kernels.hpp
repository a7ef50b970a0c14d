#pragma once
// Correspondence (non-ordinary state-based) kinematics and force state on raw arrays (Silling et
// al. 2007, J. Elasticity 88:151, section 18), with Peridigm's finite-deformation kinematics
// (Flanagan & Taylor 1987) and three ways to resist the formulation's zero-energy modes.
//
//   shape tensor        K_i = sum_j omega (1 - d) xi (x) xi V_j
//   deformation grad.   F_i = (sum_j omega (1 - d) Y (x) xi V_j) K_i^-1,   Y = y_j - y_i
//   its rate            Fdot_i = (sum_j omega (1 - d) (v_j - v_i) (x) xi V_j) K_i^-1
//   force state         T_ij = omega (1 - d) P_i K_i^-1 xi   (P the first Piola-Kirchhoff stress);
//                       the pair force density on i is (T_ij - T_ji) V_j.
// Matrices are 3x3 row-major (9 doubles per point). `bond_damage` may be null.
#include "core/mat3.hpp"

#include <cmath>

namespace kerf::correspondence {

// Which bonds of the correspondence sums a point leaves out besides broken ones (each may be null):
// bonds longer than support[i] (the local gradient of points at essential boundaries and contact
// surfaces; infinity elsewhere), and bonds to a released point (released[j] > 0: a point that
// lost its shape tensor leaves its neighbors' sums too, so it becomes a free particle instead of
// being pushed by forces it no longer answers).
struct BondMask {
  const double* support = nullptr;
  const double* released = nullptr;
  bool skip(int i, int j, double zeta) const { return (support && zeta > support[i]) || (released && released[j] > 0.0); }
};

// A point whose shape tensor could not be inverted (or whose F is inverted) carries no
// correspondence force: its K^-1 is zero (a positive definite K^-1 has a positive diagonal).
inline bool is_released(const double* k_inverse) { return !(k_inverse[0] > 0.0) && !(k_inverse[4] > 0.0) && !(k_inverse[8] > 0.0); }

// K^-1, F and (when `v` is given) Fdot for owned points [begin, end), in one pass over the bonds.
// `mask`: the bonds left out besides broken ones (BondMask).
// `known_k_inverse` (optional): the points' K^-1 when it cannot have changed since it was computed.
// Returns the number of points whose shape tensor is singular (fewer than three independent
// surviving bonds): their K^-1 is set to zero, which marks them released (see is_released), and
// their F and Fdot to the identity and zero.
template <class Omega>
int kinematics(int begin, int end, const int* offsets, const int* neighbors, const double* x, const double* y,
               const double* v, const double* volume, const double* horizon, const float* bond_damage,
               const Omega& omega, double* k_inverse, double* deformation_gradient, double* deformation_gradient_rate,
               const BondMask& mask = {}, const double* known_k_inverse = nullptr) {
  int singular = 0;
  for (int i = begin; i < end; ++i) {
    // With K^-1 known (no damage, no local gradient: it cannot have changed), only F and Fdot.
    const bool known = known_k_inverse != nullptr;
    double K[9] = {0}, N[9] = {0}, Ndot[9] = {0};
    for (int b = offsets[i]; b < offsets[i + 1]; ++b) {
      const int j = neighbors[b];
      const double xi[3] = {x[3 * j] - x[3 * i], x[3 * j + 1] - x[3 * i + 1], x[3 * j + 2] - x[3 * i + 2]};
      const double zeta = std::sqrt(xi[0] * xi[0] + xi[1] * xi[1] + xi[2] * xi[2]);
      if (mask.skip(i, j, zeta)) continue;  // a local-gradient point's far bonds, a released neighbor
      const double Y[3] = {y[3 * j] - y[3 * i], y[3 * j + 1] - y[3 * i + 1], y[3 * j + 2] - y[3 * i + 2]};
      const double w = omega(zeta, horizon[i]) * (bond_damage ? 1.0 - bond_damage[b] : 1.0) * volume[j];
      const double wxi[3] = {w * xi[0], w * xi[1], w * xi[2]};
      if (!known) {
        K[0] += wxi[0] * xi[0], K[1] += wxi[0] * xi[1], K[2] += wxi[0] * xi[2];  // symmetric: the upper half
        K[4] += wxi[1] * xi[1], K[5] += wxi[1] * xi[2], K[8] += wxi[2] * xi[2];
      }
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) N[3 * r + c] += Y[r] * wxi[c];
      if (v) {
        const double dv[3] = {v[3 * j] - v[3 * i], v[3 * j + 1] - v[3 * i + 1], v[3 * j + 2] - v[3 * i + 2]};
        for (int r = 0; r < 3; ++r)
          for (int c = 0; c < 3; ++c) Ndot[3 * r + c] += dv[r] * wxi[c];
      }
    }
    double* Ki = k_inverse + 9 * i;
    double* Fi = deformation_gradient + 9 * i;
    bool invertible;
    if (known) {
      for (int k = 0; k < 9; ++k) Ki[k] = known_k_inverse[9 * i + k];
      invertible = !is_released(Ki);
    } else {
      K[3] = K[1], K[6] = K[2], K[7] = K[5];
      // A shape tensor this ill-conditioned cannot give a meaningful F: det K against (tr K / 3)^3
      // (1 for an isotropic neighborhood, about 0.1 to 0.5 at faces and corners of a lattice)
      // below 1e-3 means one direction carries less than about 3e-4 of the others' weight
      // (bonds nearly in a plane or on a line: a point that has lost most of its bonds).
      const double third = mat3::trace(K) / 3.0;
      invertible = third > 0 && mat3::invert(K, Ki) > 1e-3 * third * third * third;
    }
    if (!invertible) {
      for (int k = 0; k < 9; ++k) Ki[k] = 0.0;
      mat3::identity(Fi);
      if (v)
        for (int k = 0; k < 9; ++k) deformation_gradient_rate[9 * i + k] = 0.0;
      ++singular;
      continue;
    }
    mat3::mul(N, Ki, Fi);
    if (v) mat3::mul(Ndot, Ki, deformation_gradient_rate + 9 * i);
  }
  return singular;
}


// One point's incremental polar decomposition F = V R and unrotated rate of deformation
// d = R^T D R over a step dt (Flanagan & Taylor 1987, eqs. 10-13, 36, 44; Peridigm's algorithm):
//   L = Fdot F^-1, D = sym L, W = skew L
//   z_i = e_ikj (D V)_jk, w_i = -1/2 e_ijk W_jk, omega = w + (tr(V) I - V)^-1 z
//   R_n+1 = Q R_n with Q = exp(dt Omega) = I + sin(dt |omega|)/|omega| Omega + (1 - cos(dt |omega|))/|omega|^2 Omega^2
//   V_n+1 = V_n + dt (L V_n - V_n Omega)
// Returns false when F is singular (nothing is written then).
// How Q is built from the spin (`Rotation Increment`): Rodrigues' formula, exp(dt Omega), or
// Peridigm's, which has the opposite sign on its second term, so its Q (and R) drift from a
// rotation under spin by (dt |omega|)^2 per step; kept only to reproduce Peridigm's results.
enum class RotationIncrement { Rodrigues, Peridigm };
inline bool rotation_update(const double* F, const double* F_dot, const double* V_n, const double* R_n, double dt,
                            double* V_np1, double* R_np1, double* d,
                            RotationIncrement increment = RotationIncrement::Rodrigues) {
  double F_inv[9], L[9];
  const double J = mat3::invert(F, F_inv);
  if (J == 0.0 || !std::isfinite(J)) return false;
  mat3::mul(F_dot, F_inv, L);
  double D[9], W[9];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      D[3 * r + c] = 0.5 * (L[3 * r + c] + L[3 * c + r]);
      W[3 * r + c] = 0.5 * (L[3 * r + c] - L[3 * c + r]);
    }
  double A[9];
  mat3::mul(D, V_n, A);
  const double z[3] = {A[7] - A[5], A[2] - A[6], A[3] - A[1]};
  const double w[3] = {0.5 * (W[7] - W[5]), 0.5 * (W[2] - W[6]), 0.5 * (W[3] - W[1])};
  const double trV = mat3::trace(V_n);
  double M[9], M_inv[9] = {0};
  for (int k = 0; k < 9; ++k) M[k] = (k % 4 == 0 ? trV : 0.0) - V_n[k];
  mat3::invert(M, M_inv);
  double Mz[3];
  mat3::apply(M_inv, z, Mz);
  const double om[3] = {w[0] + Mz[0], w[1] + Mz[1], w[2] + Mz[2]};
  const double Omega[9] = {0.0, -om[2], om[1], om[2], 0.0, -om[0], -om[1], om[0], 0.0};
  const double om2 = om[0] * om[0] + om[1] * om[1] + om[2] * om[2];
  double Q[9];
  mat3::identity(Q);
  if (om2 > 1e-30) {
    const double m = std::sqrt(om2);
    const double s1 = std::sin(dt * m) / m;
    const double s2 = (increment == RotationIncrement::Peridigm ? -1.0 : 1.0) * (1.0 - std::cos(dt * m)) / om2;
    double Omega2[9];
    mat3::mul(Omega, Omega, Omega2);
    for (int k = 0; k < 9; ++k) Q[k] += s1 * Omega[k] + s2 * Omega2[k];
  }
  mat3::mul(Q, R_n, R_np1);
  double LV[9], VO[9];
  mat3::mul(L, V_n, LV);
  mat3::mul(V_n, Omega, VO);
  for (int k = 0; k < 9; ++k) V_np1[k] = V_n[k] + dt * (LV[k] - VO[k]);
  double DR[9];
  mat3::mul(D, R_np1, DR);
  mat3::mul_at(R_np1, DR, d);
  return true;
}

// How the zero-energy modes of the correspondence force state are resisted.
struct Stabilization {
  enum class Kind {
    None,
    // Littlewood's hourglass force (Peridigm's `Hourglass Coefficient` C): the part of the
    // affine prediction F xi that the deformed bond Y falls short of, along Y, is pushed back
    // with a PMB-like stiffness c = C 18 K / (pi delta^4):
    //   h = c ((F xi - Y) . Y/|Y|) / |xi|,   f_i -= h (Y/|Y|) V_j,   f_j += h (Y/|Y|) V_i
    Hourglass,
    // A force state on the whole non-uniform part of the deformation, z = Y - F xi (Silling 2017,
    // CMAME 322:42; Wu & Ren 2015 take its stiffness from the material):
    //   T_s = omega (1 - d) G_i z,   G_i given per point (`stiffness`).
    // Since sum_j omega z (x) xi V_j = 0 by the definition of F, T_s is exactly the derivative of
    // the energy (G_i / 2) sum_j omega (1 - d) |z|^2 V_j: it conserves energy, vanishes for every
    // affine deformation, and adds nothing to the stress a homogeneous test measures.
    NonUniform
  };
  Kind kind = Kind::None;
  double hourglass_constant = 0.0;  // Hourglass: C 18 K / pi (divided by delta^4 per point)
  const double* stiffness = nullptr;  // NonUniform: G_i (Pa / m^5) per point
};

// Adds the force densities of T_ij = omega (1 - d) A_i xi (A_i = P_i K_i^-1, 9 per point) and of
// the stabilization: +T V_j on i and -T V_i on j (owned and ghost j: the caller sums ghosts into
// their owners). The stabilization's share is also added to `stabilization_force` (Peridigm's
// Hourglass_Force_Density) when that is given. Released points (K^-1 = 0) contribute nothing;
// `mask` as in kinematics.
namespace detail {
template <Stabilization::Kind kind, class Omega>
void add_force(int begin, int end, const int* offsets, const int* neighbors, const double* x, const double* y,
               const double* volume, const double* horizon, const float* bond_damage, const Omega& omega,
               const double* pk1_k_inverse, const double* k_inverse, const double* deformation_gradient,
               const Stabilization& stab, double* force, double* stabilization_force, const BondMask& mask) {
  using Kind = Stabilization::Kind;
  for (int i = begin; i < end; ++i) {
    if (is_released(k_inverse + 9 * i)) continue;
    const double* A = pk1_k_inverse + 9 * i;
    const double* F = deformation_gradient + 9 * i;
    const double d2 = horizon[i] * horizon[i];
    const double hourglass = kind == Kind::Hourglass ? stab.hourglass_constant / (d2 * d2) : 0.0;
    const double G = kind == Kind::NonUniform ? stab.stiffness[i] : 0.0;
    // The non-uniform force state folds into one matrix: A xi + G (Y - F xi) = (A - G F) xi + G Y.
    double B[9];
    for (int k = 0; k < 9; ++k) B[k] = kind == Kind::NonUniform ? A[k] - G * F[k] : A[k];
    const double Vi = volume[i];
    for (int b = offsets[i]; b < offsets[i + 1]; ++b) {
      const int j = neighbors[b];
      const double xi[3] = {x[3 * j] - x[3 * i], x[3 * j + 1] - x[3 * i + 1], x[3 * j + 2] - x[3 * i + 2]};
      const double zeta = std::sqrt(xi[0] * xi[0] + xi[1] * xi[1] + xi[2] * xi[2]);
      if (mask.skip(i, j, zeta)) continue;  // the same bonds as the point's F
      const double intact = bond_damage ? 1.0 - bond_damage[b] : 1.0;
      const double w = omega(zeta, horizon[i]) * intact;
      if (w == 0.0) continue;
      const double Vj = volume[j];
      double t[3];
      mat3::apply(B, xi, t);
      if (kind == Kind::NonUniform) {
        const double Y[3] = {y[3 * j] - y[3 * i], y[3 * j + 1] - y[3 * i + 1], y[3 * j + 2] - y[3 * i + 2]};
        for (int r = 0; r < 3; ++r) t[r] += G * Y[r];
        if (stabilization_force) {
          double Fxi[3];
          mat3::apply(F, xi, Fxi);
          for (int r = 0; r < 3; ++r) {
            const double s = w * G * (Y[r] - Fxi[r]);
            stabilization_force[3 * i + r] += s * Vj;
            stabilization_force[3 * j + r] -= s * Vi;
          }
        }
      }
      for (int r = 0; r < 3; ++r) {
        force[3 * i + r] += w * t[r] * Vj;
        force[3 * j + r] -= w * t[r] * Vi;
      }
      if (kind == Kind::Hourglass) {
        // Peridigm applies the bond damage factor but not the influence function here.
        const double Y[3] = {y[3 * j] - y[3 * i], y[3 * j + 1] - y[3 * i + 1], y[3 * j + 2] - y[3 * i + 2]};
        const double len = std::sqrt(Y[0] * Y[0] + Y[1] * Y[1] + Y[2] * Y[2]);
        if (len == 0.0 || zeta == 0.0) continue;
        double Fxi[3];
        mat3::apply(F, xi, Fxi);
        const double dot = (Fxi[0] - Y[0]) * Y[0] + (Fxi[1] - Y[1]) * Y[1] + (Fxi[2] - Y[2]) * Y[2];
        const double h = -intact * hourglass * (dot / zeta) / len;
        for (int r = 0; r < 3; ++r) {
          const double s = h * Y[r];
          force[3 * i + r] += s * Vj;
          force[3 * j + r] -= s * Vi;
          if (stabilization_force) {
            stabilization_force[3 * i + r] += s * Vj;
            stabilization_force[3 * j + r] -= s * Vi;
          }
        }
      }
    }
  }
}
}  // namespace detail

template <class Omega>
void add_force(int begin, int end, const int* offsets, const int* neighbors, const double* x, const double* y,
               const double* volume, const double* horizon, const float* bond_damage, const Omega& omega,
               const double* pk1_k_inverse, const double* k_inverse, const double* deformation_gradient,
               const Stabilization& stab, double* force, double* stabilization_force, const BondMask& mask = {}) {
  using Kind = Stabilization::Kind;
  switch (stab.kind) {
    case Kind::None:
      return detail::add_force<Kind::None>(begin, end, offsets, neighbors, x, y, volume, horizon, bond_damage, omega,
                                           pk1_k_inverse, k_inverse, deformation_gradient, stab, force, stabilization_force,
                                           mask);
    case Kind::Hourglass:
      return detail::add_force<Kind::Hourglass>(begin, end, offsets, neighbors, x, y, volume, horizon, bond_damage, omega,
                                                pk1_k_inverse, k_inverse, deformation_gradient, stab, force,
                                                stabilization_force, mask);
    case Kind::NonUniform:
      return detail::add_force<Kind::NonUniform>(begin, end, offsets, neighbors, x, y, volume, horizon, bond_damage, omega,
                                                 pk1_k_inverse, k_inverse, deformation_gradient, stab, force,
                                                 stabilization_force, mask);
  }
}

// The size of the non-uniform part of the deformation around each point,
//   n_i = sum_j omega (1 - d) |Y - F_i xi|^2 V_j / sum_j omega (1 - d) |xi|^2 V_j,
// a squared strain: zero for every affine deformation, and what a zero-energy mode grows.
template <class Omega>
void nonuniform_measure(int begin, int end, const int* offsets, const int* neighbors, const double* x, const double* y,
                        const double* volume, const double* horizon, const float* bond_damage, const Omega& omega,
                        const double* deformation_gradient, double* measure, const BondMask& mask = {}) {
  for (int i = begin; i < end; ++i) {
    double num = 0.0, den = 0.0;
    for (int b = offsets[i]; b < offsets[i + 1]; ++b) {
      const int j = neighbors[b];
      const double xi[3] = {x[3 * j] - x[3 * i], x[3 * j + 1] - x[3 * i + 1], x[3 * j + 2] - x[3 * i + 2]};
      const double zeta2 = xi[0] * xi[0] + xi[1] * xi[1] + xi[2] * xi[2];
      if (mask.skip(i, j, std::sqrt(zeta2))) continue;
      const double w = omega(std::sqrt(zeta2), horizon[i]) * (bond_damage ? 1.0 - bond_damage[b] : 1.0) * volume[j];
      double Fxi[3];
      mat3::apply(deformation_gradient + 9 * i, xi, Fxi);
      double z2 = 0.0;
      for (int r = 0; r < 3; ++r) {
        const double z = y[3 * j + r] - y[3 * i + r] - Fxi[r];
        z2 += z * z;
      }
      num += w * z2;
      den += w * zeta2;
    }
    measure[i] = den > 0.0 ? num / den : 0.0;
  }
}

}  // namespace kerf::correspondence
