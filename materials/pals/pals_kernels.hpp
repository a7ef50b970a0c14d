#pragma once
// Position-aware linear solid (PALS; Mitchell, Silling & Littlewood, "A position-aware linear
// solid constitutive model for peridynamics", J. Mech. Mater. Struct. 10 (2015) 539; "MSL" below)
// kernels on raw arrays. Bonds are CSR over owned points; positions and volumes span owned + ghost
// points; `bond_damage` may be null (no damage model).
//
// PALS is the LPS energy with two influence functions per point instead of one: omega weights
// the dilatation, sigma the deviatoric extension (MSL),
//   theta_i = sum_j mu_b omega_b |xi| e V_j,                        e = |y_j - y_i| - |xi|
//   W_i     = K theta_i^2 / 2 + G sum_j mu_b sigma_b eps^2 V_j,      eps = e - theta_i |xi| / 3
// (mu_b = 1 - bond damage). Each is a trial function plus a quadratic form in the bond whose six
// coefficients (the Lagrange multipliers) are fixed per point from its reference neighborhood so
// that the point reproduces the local values for the six strain modes whatever its
// neighborhood's shape (MSL's "matching deformations"):
//   omega(xi) = omega0(|xi|) + sum_k lambda_k q_k(xi),  q = (a^2, b^2, c^2, 2ab, 2ac, 2bc)
//   sigma(xi) = sigma0(|xi|) + sum_k tau_k d_k(xi)^2,   d = (a^2/r - r/3, b^2/r - r/3, c^2/r - r/3,
//                                                           2ab/r, 2ac/r, 2bc/r)
// with xi = (a, b, c), r = |xi|, and the moment conditions
//   sum_j mu omega q_k V_j = (1, 1, 1, 0, 0, 0)_k          (so sum omega xi (x) xi V = I)
//   sum_j mu sigma d_k^2 V_j = (2/3, 2/3, 2/3, 2, 2, 2)_k
// Under a uniform strain of one mode (u = eps x e_x, or a simple shear) they make theta and W
// the local ones exactly (to first order in the strain); they are two 6x6 linear systems
// A lambda = r_dil, B tau = r_dev per point:
//   A_kl = sum mu q_k q_l V,   r_dil,k = target_k - sum mu omega0 q_k V
//   B_kl = sum mu d_k^2 d_l^2 V, r_dev,k = target_k - sum mu sigma0 d_k^2 V.
// The force state is dW/de (Peridigm's form with the "PALS pressure" p):
//   m_i = sum_j mu sigma |xi|^2 V_j,  S_i = sum_j mu sigma |xi| e V_j,
//   p_i = (K + 2G m_i / 9) theta_i - (2G/3) S_i,   t_b = mu_b (p_i omega_b |xi| + 2G sigma_b eps_b).
// The Lagrange multipliers, normalizations and weighted volume use Peridigm's pals.cxx arithmetic
// and order (they match its gold file to 1e-14); the force loop is rearranged for speed (sigma
// from the squared components and 1/|xi|^2, two bonds at a time) and agrees with Peridigm's
// forces to round-off (4e-8 against its gold). Citations "MSL" name the paper's constructs (its
// equation numbers were not at hand when this was written).
#include <Eigen/Dense>

#include "core/simd.hpp"
#include "core/stretch_breaking.hpp"

#include <algorithm>
#include <cmath>

namespace kerf::pals {

constexpr int kMultipliers = 6;

// The quadratic part lambda . q of the dilatation influence function of a bond.
inline double dilatation_quadratic(const double* lambda, double a, double b, double c) {
  return lambda[0] * a * a + lambda[1] * b * b + lambda[2] * c * c + 2.0 * (lambda[3] * a * b + lambda[4] * a * c + lambda[5] * b * c);
}

// The quadratic part sum_k tau_k d_k^2 of the deviatoric influence function, r = |xi|.
inline double deviatoric_quadratic(const double* tau, double a, double b, double c, double r) {
  const double avg = r / 3.0;
  const double d0 = a * a / r - avg, d1 = b * b / r - avg, d2 = c * c / r - avg;
  const double d3 = 2 * a * b / r, d4 = 2 * a * c / r, d5 = 2 * b * c / r;
  return tau[0] * d0 * d0 + tau[1] * d1 * d1 + tau[2] * d2 * d2 + tau[3] * d3 * d3 + tau[4] * d4 * d4 + tau[5] * d5 * d5;
}

// How a point's systems were solved; Intact: the surviving bonds' multipliers were inadmissible
// and the point keeps its intact ones (see reference_state_point).
enum class Solve { Exact, LeastSquares, NoBonds, Intact };

// The Lagrange multipliers of point i from its surviving bonds (mu = 1 - damage): the two 6x6
// moment systems above, formed in Peridigm's order; a direction missing from the neighborhood
// (all bonds in a plane: A_kk / trace A < 1e-15) drops that mode from both systems, as Peridigm
// does for 2D meshes. The systems are solved by LU with partial pivoting (Peridigm: LAPACK
// dgetrf/dgetrs). Where damage leaves too few independent bonds for the conditions (reciprocal
// condition number below 1e-12), the minimum-norm least-squares multipliers are used instead (the
// moment conditions met as closely as the surviving bonds allow, in the least-squares sense); a point
// with no surviving bond gets zero multipliers (it carries no force).
template <class Omega0, class Sigma0>
Solve point_multipliers(int i, const int* offsets, const int* neighbors, const double* x, const double* volume,
                        const float* bond_damage, double horizon, const Omega0& omega0, const Sigma0& sigma0,
                        double* lambda, double* tau) {
  using Mat = Eigen::Matrix<double, kMultipliers, kMultipliers>;
  using Vec = Eigen::Matrix<double, kMultipliers, 1>;
  Mat A = Mat::Zero(), B = Mat::Zero();
  Vec r_dil = Vec::Zero(), r_dev = Vec::Zero();
  const double x0 = x[3 * i], y0 = x[3 * i + 1], z0 = x[3 * i + 2];
  double surviving = 0.0;
  for (int bnd = offsets[i]; bnd < offsets[i + 1]; ++bnd) {
    const double mu = bond_damage ? 1.0 - bond_damage[bnd] : 1.0;
    if (mu == 0.0) continue;
    surviving += mu;
    const int j = neighbors[bnd];
    const double vol = mu * volume[j];
    const double a = x[3 * j] - x0, b = x[3 * j + 1] - y0, c = x[3 * j + 2] - z0;
    const double a2 = a * a, b2 = b * b, c2 = c * c, ab = a * b, ac = a * c, bc = b * c;
    const double q[kMultipliers] = {a2, b2, c2, 2 * ab, 2 * ac, 2 * bc};
    for (int k = 0; k < kMultipliers; ++k)
      for (int l = 0; l < kMultipliers; ++l) A(k, l) += q[k] * q[l] * vol;
    const double r = std::sqrt(a2 + b2 + c2), avg = r / 3.0;
    const double d[kMultipliers] = {a2 / r - avg, b2 / r - avg, c2 / r - avg, 2 * ab / r, 2 * ac / r, 2 * bc / r};
    double d2[kMultipliers];
    for (int k = 0; k < kMultipliers; ++k) d2[k] = d[k] * d[k];
    for (int k = 0; k < kMultipliers; ++k)
      for (int l = 0; l < kMultipliers; ++l) B(k, l) += d2[k] * d2[l] * vol;
    const double w0 = omega0(r, horizon), s0 = sigma0(r, horizon);
    for (int k = 0; k < kMultipliers; ++k) {
      r_dil[k] += w0 * q[k] * vol;
      r_dev[k] += s0 * d[k] * d[k] * vol;
    }
  }
  if (!(surviving > 0.0)) {
    for (int k = 0; k < kMultipliers; ++k) lambda[k] = tau[k] = 0.0;
    return Solve::NoBonds;
  }
  const double target_dil[kMultipliers] = {1, 1, 1, 0, 0, 0};
  const double target_dev[kMultipliers] = {2.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0, 2, 2, 2};
  for (int k = 0; k < kMultipliers; ++k) {
    r_dil[k] = target_dil[k] - r_dil[k];
    r_dev[k] = target_dev[k] - r_dev[k];
  }
  const double trace = A.trace();
  for (int k = 0; k < kMultipliers; ++k) {
    if (trace == 0.0 || A(k, k) / trace < 1e-15) {
      A.row(k).setZero(), A.col(k).setZero(), B.row(k).setZero(), B.col(k).setZero();
      A(k, k) = B(k, k) = 1.0;
      r_dil[k] = r_dev[k] = 0.0;
    }
  }
  Solve how = Solve::Exact;
  auto solve = [&how](const Mat& M, const Vec& rhs, double* out) {
    Eigen::PartialPivLU<Mat> lu(M);
    Vec s;
    if (lu.rcond() > 1e-12) {
      s = lu.solve(rhs);
    } else {
      s = Eigen::CompleteOrthogonalDecomposition<Mat>(M).solve(rhs);
      how = Solve::LeastSquares;
    }
    for (int k = 0; k < kMultipliers; ++k) out[k] = std::isfinite(s[k]) ? s[k] : 0.0;
  };
  solve(A, r_dil, lambda);
  solve(B, r_dev, tau);
  return how;
}

// m_i = sum_j mu sigma |xi|^2 V_j: the weighted volume with the deviatoric influence function
// (Peridigm's Weighted_Volume for Pals), surviving bonds only.
template <class Sigma0>
double point_weighted_volume(int i, const int* offsets, const int* neighbors, const double* x, const double* volume,
                             const float* bond_damage, double horizon, const Sigma0& sigma0, const double* tau,
                             double deviatoric_normalization) {
  const double x0 = x[3 * i], y0 = x[3 * i + 1], z0 = x[3 * i + 2];
  double m = 0.0;
  for (int bnd = offsets[i]; bnd < offsets[i + 1]; ++bnd) {
    const double mu = bond_damage ? 1.0 - bond_damage[bnd] : 1.0;
    if (mu == 0.0) continue;
    const int j = neighbors[bnd];
    const double a = x[3 * j] - x0, b = x[3 * j + 1] - y0, c = x[3 * j + 2] - z0;
    const double xi2 = a * a + b * b + c * c, r = std::sqrt(xi2);
    const double sigma = deviatoric_normalization * (sigma0(r, horizon) + deviatoric_quadratic(tau, a, b, c, r));
    m += mu * sigma * xi2 * volume[j];
  }
  return m;
}

// Per-point reference state of PALS: multipliers (6 + 6 interleaved per point), normalizations
// and weighted volume. `damage_sum` (may be null) records the sum of the point's bond damage
// these were computed with, so that a later change is detected (see dilatation_and_force).
// Peridigm's normalizations are 1 (its "scaling off"): the moment conditions already fix both
// functions' scale.
struct ReferenceState {
  double* lambda = nullptr;      // 6 per point: Lagrange_Multiplier_Dilatation_1..6
  double* tau = nullptr;         // 6 per point: Lagrange_Multiplier_Deviatoric_1..6
  double* omega_norm = nullptr;  // Dilatation_Normalization
  double* sigma_norm = nullptr;  // Deviatoric_Normalization
  double* m = nullptr;           // Weighted_Volume
  double* damage_sum = nullptr;  // sum of bond damage at the last computation
};

inline double point_damage_sum(int i, const int* offsets, const float* bond_damage) {
  double sum = 0.0;
  if (bond_damage)
    for (int bnd = offsets[i]; bnd < offsets[i + 1]; ++bnd) sum += bond_damage[bnd];
  return sum;
}

// The largest |omega| and |sigma| and the smallest sigma over point i's surviving bonds, for
// multipliers lambda, tau (normalizations 1).
struct InfluenceRange {
  double omega_max = 0.0, sigma_max = 0.0, sigma_min = INFINITY;
};
template <class Omega0, class Sigma0>
InfluenceRange influence_range(int i, const int* offsets, const int* neighbors, const double* x,
                               const float* bond_damage, double horizon, const Omega0& omega0, const Sigma0& sigma0,
                               const double* lambda, const double* tau) {
  const double x0 = x[3 * i], y0 = x[3 * i + 1], z0 = x[3 * i + 2];
  InfluenceRange g;
  for (int bnd = offsets[i]; bnd < offsets[i + 1]; ++bnd) {
    if (bond_damage && bond_damage[bnd] >= 1.0f) continue;
    const int j = neighbors[bnd];
    const double a = x[3 * j] - x0, b = x[3 * j + 1] - y0, c = x[3 * j + 2] - z0;
    const double r = std::sqrt(a * a + b * b + c * c);
    const double omega = omega0(r, horizon) + dilatation_quadratic(lambda, a, b, c);
    const double sigma = sigma0(r, horizon) + deviatoric_quadratic(tau, a, b, c, r);
    g.omega_max = std::max(g.omega_max, std::abs(omega));
    g.sigma_max = std::max(g.sigma_max, std::abs(sigma));
    g.sigma_min = std::min(g.sigma_min, sigma);
  }
  return g;
}

// How far a damaged point's influence functions may be raised above its intact ones (the largest
// surviving |omega| and |sigma| against the intact neighborhood's largest), and how far below the
// intact point's smallest sigma (or 0, if that is positive) sigma may fall, as a fraction of the
// intact largest |sigma|. Measured on a lattice (delta = 3 dx, trial functions 1 in SI units at
// dx = 1 cm; tests/pals_test.cpp), |omega| (|sigma|) amplification and smallest sigma: a half
// space 2.5 (1.8), +0.12; a quarter space 9.1 (2.1), +0.12; an octant, a cube's corner, 13.6
// (3.4), +0.22; a belt (every bond within 45 degrees of an axis broken) 2.3 (4.1), -1.95; the
// bonds in a 60- or 40-degree cone 8.8 (23), -19 and 56 (35), -35.
constexpr double kAmplificationLimit = 20.0;
constexpr double kNegativeSigmaTolerance = 0.25;

// Whether a damaged point's influence functions `now` are admissible against its intact ones
// (see reference_state_point).
inline bool admissible(const InfluenceRange& now, const InfluenceRange& intact) {
  return now.sigma_min >= std::min(0.0, intact.sigma_min) - kNegativeSigmaTolerance * intact.sigma_max &&
         now.omega_max <= kAmplificationLimit * intact.omega_max && now.sigma_max <= kAmplificationLimit * intact.sigma_max;
}

// Point i's reference state from its surviving bonds. The multipliers that make a damaged
// neighborhood reproduce the local response are used only while they are admissible:
//  - sigma no more negative than the intact point's own (within kNegativeSigmaTolerance): a
//    negative sigma makes the deviatoric energy sum G sigma eps^2 V indefinite. On
//    regression/kerf/pals_broken_bonds_dynamics (every bond within 45 degrees of x broken: belts) the
//    recomputed multipliers give the affine energy density exactly, but the strain energy went
//    negative within 10 steps and the cube blew up (kinetic energy 4e4 times the initial strain
//    energy);
//  - neither function raised above kAmplificationLimit times its intact largest: the surviving
//    bonds' stiffness would outgrow the stable time step, which is estimated once from the
//    intact body.
// A point that fails keeps its intact multipliers and loses the broken bonds' share, as in
// Peridigm's Pals, which never recomputes. (Without this rule the LCM scene blew up: multipliers
// 10^3 times the intact ones at points left with half their bonds in a cone.)
template <class Omega0, class Sigma0>
Solve reference_state_point(int i, const int* offsets, const int* neighbors, const double* x, const double* volume,
                            const float* bond_damage, const double* horizon, const Omega0& omega0,
                            const Sigma0& sigma0, const ReferenceState& s) {
  double* lambda = s.lambda + kMultipliers * i;
  double* tau = s.tau + kMultipliers * i;
  Solve how = point_multipliers(i, offsets, neighbors, x, volume, bond_damage, horizon[i], omega0, sigma0, lambda, tau);
  const double damage_sum = point_damage_sum(i, offsets, bond_damage);
  if (damage_sum > 0.0 && how != Solve::NoBonds) {
    double lambda0[kMultipliers], tau0[kMultipliers];
    point_multipliers(i, offsets, neighbors, x, volume, nullptr, horizon[i], omega0, sigma0, lambda0, tau0);
    const InfluenceRange intact = influence_range(i, offsets, neighbors, x, nullptr, horizon[i], omega0, sigma0, lambda0, tau0);
    const InfluenceRange now = influence_range(i, offsets, neighbors, x, bond_damage, horizon[i], omega0, sigma0, lambda, tau);
    if (!admissible(now, intact)) {
      std::copy(lambda0, lambda0 + kMultipliers, lambda);
      std::copy(tau0, tau0 + kMultipliers, tau);
      how = Solve::Intact;
    }
  }
  s.omega_norm[i] = 1.0;
  s.sigma_norm[i] = 1.0;
  s.m[i] = point_weighted_volume(i, offsets, neighbors, x, volume, bond_damage, horizon[i], sigma0, tau, s.sigma_norm[i]);
  if (s.damage_sum) s.damage_sum[i] = damage_sum;
  return how;
}

// Every point of [begin, end); returns how many needed the least-squares fallback.
template <class Omega0, class Sigma0>
int reference_state(int begin, int end, const int* offsets, const int* neighbors, const double* x, const double* volume,
                    const float* bond_damage, const double* horizon, const Omega0& omega0, const Sigma0& sigma0,
                    const ReferenceState& s) {
  int fallback = 0;
  for (int i = begin; i < end; ++i)
    fallback += reference_state_point(i, offsets, neighbors, x, volume, bond_damage, horizon, omega0, sigma0, s) ==
                Solve::LeastSquares;
  return fallback;
}

// One bond's share of point i's sums, for one
// bond (T = double) or two (T = v2d): omega and sigma with the point's multipliers, the
// extension e, and the theta and PALS-pressure terms mu omega |xi| e V, -mu (2G sigma |xi|/3) e V.
// sigma's quadratic part from the squares and 1/|xi|^2: d_0 = (2a^2 - b^2 - c^2)/(3r), d_3 = 2ab/r, ...
struct Influence {
  const double* lambda;
  const double* tau;
  double omega_norm, sigma_norm, two_mu;
};
template <class T>
struct BondTerms {
  T e, omega, sigma, theta_term, pressure_term;
};
template <class T>
inline BondTerms<T> bond_terms(const Influence& c, T a, T b, T cc, T zeta2, T zeta, T len, T w0, T s0, T mu, T vj) {
  const double* l = c.lambda;
  const double* t = c.tau;
  const T a2 = a * a, b2 = b * b, c2 = cc * cc, ab = a * b, ac = a * cc, bc = b * cc;
  BondTerms<T> r;
  r.e = len - zeta;
  r.omega = c.omega_norm * (w0 + l[0] * a2 + l[1] * b2 + l[2] * c2 + 2.0 * (l[3] * ab + l[4] * ac + l[5] * bc));
  const T n0 = 2.0 * a2 - b2 - c2, n1 = 2.0 * b2 - a2 - c2, n2 = 2.0 * c2 - a2 - b2;
  const T inv_r2 = 1.0 / zeta2;
  r.sigma = c.sigma_norm * (s0 + inv_r2 * ((t[0] * n0 * n0 + t[1] * n1 * n1 + t[2] * n2 * n2) * (1.0 / 9.0) +
                                           4.0 * (t[3] * ab * ab + t[4] * ac * ac + t[5] * bc * bc)));
  r.theta_term = mu * r.omega * zeta * r.e * vj;
  r.pressure_term = -mu * (c.two_mu * (r.sigma * zeta) / 3.0) * r.e * vj;
  return r;
}

// The force loop's per-bond reference quantities, which change only with the point's multipliers
// and normalizations: kCachedPerBond doubles per bond, |xi|, omega_b, sigma_b and the PALS-pressure
// factor 2G sigma_b |xi| / 3, by bond_terms' arithmetic (so the forces are the same to the bit as
// when they are formed in the loop, which costs two of its three divisions and one of its two
// square roots per bond). `key` keeps, per point, the multipliers and normalizations its bonds'
// values were formed from (kCacheKey doubles; NaN: never formed): dilatation_and_force forms a
// point's values again whenever its reference state no longer matches them, whoever changed it
// (a recomputation after damage, a checkpoint's restore).
constexpr int kCachedPerBond = 4, kCacheKey = 2 * kMultipliers + 2;
struct BondCache {
  double* bonds = nullptr;  // kCachedPerBond per bond, indexed like the neighbor list
  double* key = nullptr;    // kCacheKey per point
};

inline bool cache_matches(int i, const ReferenceState& s, const BondCache& c) {
  const double* key = c.key + kCacheKey * i;
  const double* lambda = s.lambda + kMultipliers * i;
  const double* tau = s.tau + kMultipliers * i;
  for (int k = 0; k < kMultipliers; ++k)
    if (!(key[k] == lambda[k]) || !(key[kMultipliers + k] == tau[k])) return false;
  return key[2 * kMultipliers] == s.omega_norm[i] && key[2 * kMultipliers + 1] == s.sigma_norm[i];
}

template <class Omega0, class Sigma0>
void cache_point(int i, const int* offsets, const int* neighbors, const double* x, double horizon, const Omega0& omega0,
                 const Sigma0& sigma0, const ReferenceState& s, double two_mu, const BondCache& c) {
  const double* lambda = s.lambda + kMultipliers * i;
  const double* tau = s.tau + kMultipliers * i;
  const Influence coeff{lambda, tau, s.omega_norm[i], s.sigma_norm[i], two_mu};
  const double* xi = x + 3 * i;
  for (int b = offsets[i]; b < offsets[i + 1]; ++b) {
    const int j = neighbors[b];
    const double a = x[3 * j] - xi[0], bb = x[3 * j + 1] - xi[1], cc = x[3 * j + 2] - xi[2];
    const double zeta2 = a * a + bb * bb + cc * cc, zeta = std::sqrt(zeta2);
    const BondTerms<double> r =
        bond_terms(coeff, a, bb, cc, zeta2, zeta, zeta, omega0(zeta, horizon), sigma0(zeta, horizon), 1.0, 1.0);
    double* out = c.bonds + kCachedPerBond * static_cast<size_t>(b);
    out[0] = zeta, out[1] = r.omega, out[2] = r.sigma, out[3] = two_mu * (r.sigma * zeta) / 3.0;
  }
  double* key = c.key + kCacheKey * i;
  std::copy(lambda, lambda + kMultipliers, key);
  std::copy(tau, tau + kMultipliers, key + kMultipliers);
  key[2 * kMultipliers] = s.omega_norm[i], key[2 * kMultipliers + 1] = s.sigma_norm[i];
}

// Dilatation, PALS pressure and force of each point in one visit of its bonds, and optionally the
// energy density W_i (J/m^3, Peridigm's Stored_Elastic_Energy_Density) and the energy W_i V_i (J).
// With bond damage, a point whose damage sum differs from the one its reference state was
// computed with gets its multipliers and weighted volume recomputed from its surviving bonds
// first (only such points: a contiguous float sum per point otherwise); `recomputed` (may be
// null) counts them. `cache`: the bonds' reference quantities (BondCache; formed here where
// missing or stale). `scratch`: 8 doubles per bond of the largest neighborhood. `breaking` (may
// be null): a stretch criterion applied to each bond in loop 1 before its damage is read
// (core/stretch_breaking.hpp); a point that loses a bond there is visited again, so that its
// reference state is recomputed first, as after a separate damage pass.
template <class Omega0, class Sigma0>
void dilatation_and_force(int begin, int end, const int* offsets, const int* neighbors, const double* x,
                          const double* y, const double* volume, const float* bond_damage, const double* horizon,
                          double bulk, double shear, const Omega0& omega0, const Sigma0& sigma0,
                          const ReferenceState& s, const BondCache& cache, double* theta, double* pressure,
                          double* force_density,
                          double* energy_density, double* energy, double* scratch, int* recomputed,
                          StretchBreaking* breaking = nullptr) {
  const double two_mu = 2.0 * shear;
  for (int i = begin; i < end; ++i) {
    const int first = offsets[i], count = offsets[i + 1] - first;
    const int* nbr = neighbors + first;
    const float* dmg = bond_damage ? bond_damage + first : nullptr;
    double th, dev;
    bool broke;
    do {
      if (dmg && s.damage_sum) {
        double sum = 0.0;
        for (int b = 0; b < count; ++b) sum += dmg[b];
        if (sum != s.damage_sum[i]) {
          reference_state_point(i, offsets, neighbors, x, volume, bond_damage, horizon, omega0, sigma0, s);
          if (recomputed) ++*recomputed;
        }
      }
      if (!cache_matches(i, s, cache)) cache_point(i, offsets, neighbors, x, horizon[i], omega0, sigma0, s, two_mu, cache);
      const double* xi = x + 3 * i;
      const double* yi = y + 3 * i;
      const double* cb = cache.bonds + kCachedPerBond * static_cast<size_t>(first);
      // Loop 1: deformed bonds, theta and S, two bonds at a time (packed SSE2 square roots,
      // core/simd.hpp), with the reference quantities from the cache; the sums stay in bond order.
      // The terms are bond_terms' mu omega |xi| e V and -mu (2G sigma |xi| / 3) e V.
      th = 0.0, dev = 0.0;
      broke = false;
      int b = 0;
      for (; b + 2 <= count; b += 2) {
        const int j0 = nbr[b], j1 = nbr[b + 1];
        const v2d ex = {y[3 * j0] - yi[0], y[3 * j1] - yi[0]}, ey = {y[3 * j0 + 1] - yi[1], y[3 * j1 + 1] - yi[1]},
                  ez = {y[3 * j0 + 2] - yi[2], y[3 * j1 + 2] - yi[2]};
        const v2d len2 = ex * ex + ey * ey + ez * ez, len = sqrt2(len2);
        if (breaking) {
          for (int l = 0; l < 2; ++l) {
            const int j = nbr[b + l];
            const double dx = x[3 * j] - xi[0], dy = x[3 * j + 1] - xi[1], dz = x[3 * j + 2] - xi[2];
            broke |= breaking->apply(first + b + l, len2[l], dx * dx + dy * dy + dz * dz);
          }
        }
        const double* c0 = cb + kCachedPerBond * b;
        const double* c1 = c0 + kCachedPerBond;
        const v2d zeta = {c0[0], c1[0]}, omega = {c0[1], c1[1]}, sigma = {c0[2], c1[2]}, pdev = {c0[3], c1[3]};
        const v2d mu = dmg ? v2d{1.0 - dmg[b], 1.0 - dmg[b + 1]} : v2d{1.0, 1.0};
        const v2d vj = {volume[j0], volume[j1]};
        const v2d e = len - zeta;
        const v2d theta_term = mu * omega * zeta * e * vj, pressure_term = -mu * pdev * e * vj;
        th += theta_term[0];
        th += theta_term[1];
        dev += pressure_term[0];
        dev += pressure_term[1];
        for (int l = 0; l < 2; ++l) {
          double* sb = scratch + 8 * (b + l);
          sb[0] = zeta[l], sb[1] = e[l], sb[2] = len[l], sb[3] = ex[l], sb[4] = ey[l], sb[5] = ez[l];
          sb[6] = omega[l], sb[7] = sigma[l];
        }
      }
      for (; b < count; ++b) {
        const int j = nbr[b];
        const double ex = y[3 * j] - yi[0], ey = y[3 * j + 1] - yi[1], ez = y[3 * j + 2] - yi[2];
        const double len2 = ex * ex + ey * ey + ez * ez, len = std::sqrt(len2);
        if (breaking) {
          const double dx = x[3 * j] - xi[0], dy = x[3 * j + 1] - xi[1], dz = x[3 * j + 2] - xi[2];
          broke |= breaking->apply(first + b, len2, dx * dx + dy * dy + dz * dz);
        }
        const double* cj = cb + kCachedPerBond * b;
        const double zeta = cj[0], omega = cj[1], sigma = cj[2], pdev = cj[3];
        const double mu = dmg ? 1.0 - dmg[b] : 1.0;
        const double e = len - zeta;
        th += mu * omega * zeta * e * volume[j];
        dev += -mu * pdev * e * volume[j];
        double* sb = scratch + 8 * b;
        sb[0] = zeta, sb[1] = e, sb[2] = len, sb[3] = ex, sb[4] = ey, sb[5] = ez, sb[6] = omega, sb[7] = sigma;
      }
      // Bonds that broke in this loop change the reference state it used: again (no bond
      // breaks on the second visit, the positions being the same).
    } while (broke && s.damage_sum);
    // Peridigm adds the theta term last: p = sum(-(2G sigma |xi|/3) e V) + (K + 2G m/9) theta.
    const double p = dev + (bulk + two_mu * s.m[i] / 9.0) * th;
    theta[i] = th;
    if (pressure) pressure[i] = p;
    // Loop 2: the scalar force state over the deformed length, t / |y|, two bonds at a time
    // (packed division), into the length's slot; then the forces.
    for (int q = 0; q + 2 <= count; q += 2) {
      double* s0 = scratch + 8 * q;
      double* s1 = s0 + 8;
      const v2d zeta = {s0[0], s1[0]}, e = {s0[1], s1[1]}, len = {s0[2], s1[2]};
      const v2d omega = {s0[6], s1[6]}, sigma = {s0[7], s1[7]};
      const v2d mu = dmg ? v2d{1.0 - dmg[q], 1.0 - dmg[q + 1]} : v2d{1.0, 1.0};
      const v2d eps = e - th * zeta / 3.0;
      const v2d t = mu * (p * omega * zeta + two_mu * sigma * eps);
      const v2d safe = {len[0] > 0.0 ? len[0] : 1.0, len[1] > 0.0 ? len[1] : 1.0};
      const v2d ratio = t / safe;
      s0[2] = len[0] > 0.0 ? ratio[0] : 0.0;
      s1[2] = len[1] > 0.0 ? ratio[1] : 0.0;
      // eps is kept in the e slot for the energy.
      s0[1] = eps[0], s1[1] = eps[1];
    }
    if (count % 2) {
      double* sb = scratch + 8 * (count - 1);
      const double mu = dmg ? 1.0 - dmg[count - 1] : 1.0;
      const double eps = sb[1] - th * sb[0] / 3.0;
      const double t = mu * (p * sb[6] * sb[0] + two_mu * sb[7] * eps);
      sb[2] = sb[2] > 0.0 ? t / sb[2] : 0.0;
      sb[1] = eps;
    }
    const double vi = volume[i];
    // f_i accumulated in registers (no j equals i), as in the LPS kernel.
    double fi0 = force_density[3 * i], fi1 = force_density[3 * i + 1], fi2 = force_density[3 * i + 2];
    double w_dev = 0.0;
    for (int q = 0; q < count; ++q) {
      const int j = nbr[q];
      const double* sb = scratch + 8 * q;
      const double ratio = sb[2];
      const double fx = ratio * sb[3], fy = ratio * sb[4], fz = ratio * sb[5];
      const double vj = volume[j];
      fi0 += fx * vj;
      fi1 += fy * vj;
      fi2 += fz * vj;
      force_density[3 * j] -= fx * vi;
      force_density[3 * j + 1] -= fy * vi;
      force_density[3 * j + 2] -= fz * vi;
      if (energy_density || energy) {
        const double mu = dmg ? 1.0 - dmg[q] : 1.0;
        w_dev += mu * sb[7] * sb[1] * sb[1] * vj;
      }
    }
    force_density[3 * i] = fi0, force_density[3 * i + 1] = fi1, force_density[3 * i + 2] = fi2;
    // W = K theta^2 / 2 + G sum sigma eps^2 V (Peridigm's Pals: no 1/2 on the deviatoric sum).
    const double w = 0.5 * bulk * th * th + shear * w_dev;
    if (energy_density) energy_density[i] = w;
    if (energy) energy[i] = w * vi;
  }
}

}  // namespace kerf::pals
