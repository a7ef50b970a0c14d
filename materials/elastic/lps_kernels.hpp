#pragma once
// Linear peridynamic solid (LPS; Silling et al. 2007, J. Elasticity 88:151) kernels on raw arrays.
// Bonds are CSR over owned points; positions, volumes and forces span owned + ghost points.
// `Omega` is a functor omega(zeta, horizon); `bond_damage` may be null (no damage model).
#include <cmath>

namespace kerf::lps {

// m_i = sum_j omega |xi|^2 V_j   (weighted volume, reference configuration, all bonds)
template <class Omega>
void weighted_volume(int begin, int end, const int* offsets, const int* neighbors, const double* x,
                     const double* volume, const double* horizon, const Omega& omega, double* m) {
  for (int i = begin; i < end; ++i) {
    const double* xi = x + 3 * i;
    double sum = 0.0;
    for (int b = offsets[i]; b < offsets[i + 1]; ++b) {
      const int j = neighbors[b];
      const double dx = x[3 * j] - xi[0], dy = x[3 * j + 1] - xi[1], dz = x[3 * j + 2] - xi[2];
      const double zeta2 = dx * dx + dy * dy + dz * dz;
      sum += omega(std::sqrt(zeta2), horizon[i]) * zeta2 * volume[j];
    }
    m[i] = sum;
  }
}

// theta_i = (3 / m_i) sum_j (1 - d_ij) omega |xi| e V_j,  e = |eta + xi| - |xi|
template <class Omega>
void dilatation(int begin, int end, const int* offsets, const int* neighbors, const double* x, const double* y,
                const double* volume, const float* bond_damage, const double* m, const double* horizon,
                const Omega& omega, double* theta) {
  for (int i = begin; i < end; ++i) {
    const double* xi = x + 3 * i;
    const double* yi = y + 3 * i;
    double sum = 0.0;
    for (int b = offsets[i]; b < offsets[i + 1]; ++b) {
      const int j = neighbors[b];
      const double dx = x[3 * j] - xi[0], dy = x[3 * j + 1] - xi[1], dz = x[3 * j + 2] - xi[2];
      const double zeta = std::sqrt(dx * dx + dy * dy + dz * dz);
      const double ex = y[3 * j] - yi[0], ey = y[3 * j + 1] - yi[1], ez = y[3 * j + 2] - yi[2];
      const double e = std::sqrt(ex * ex + ey * ey + ez * ez) - zeta;
      const double intact = bond_damage ? 1.0 - bond_damage[b] : 1.0;
      sum += 3.0 * omega(zeta, horizon[i]) * intact * zeta * e * volume[j] / m[i];
    }
    theta[i] = m[i] > 0.0 ? sum : 0.0;
  }
}

// Dilatation and force of each point in one visit of its bonds (the force state of i needs only
// theta_i and m_i): a first loop over i's bonds computes theta_i and keeps each bond's deformed
// vector, length and extension in `scratch` (6 doubles per bond, sized for the largest
// neighborhood by the caller); a second loop forms the forces from them while they are in cache.
// Arithmetic and order are those of Peridigm's elastic.cxx, so results agree bit for bit.
//
// Scalar force state t = (1-d) [ omega theta (3K/m - alpha/3) |xi| + (1-d) omega alpha e ],
// alpha = 15 mu / m. The bond's force t * (unit deformed bond) acts on i with V_j and on j
// (opposite) with V_i. Stored energy of the point (optional, J, as Peridigm's
// Stored_Elastic_Energy): V_i W_i with the energy density
// W_i = K theta^2 / 2 + (alpha/2) sum_j (1-d) omega (e - theta |xi| / 3)^2 V_j.
template <class Omega>
void dilatation_and_force(int begin, int end, const int* offsets, const int* neighbors, const double* x,
                          const double* y, const double* volume, const float* bond_damage, const double* m,
                          const double* horizon, double bulk, double shear, const Omega& omega, double* theta,
                          double* force_density, double* energy, double* scratch) {
  for (int i = begin; i < end; ++i) {
    const double* xi = x + 3 * i;
    const double* yi = y + 3 * i;
    const int first = offsets[i], count = offsets[i + 1] - first;
    const int* nbr = neighbors + first;
    const float* dmg = bond_damage ? bond_damage + first : nullptr;
    if (!(m[i] > 0.0)) {
      theta[i] = 0.0;
      if (energy) energy[i] = 0.0;
      continue;
    }
    // Loop 1: bond geometry and dilatation.
    double sum = 0.0;
    for (int b = 0; b < count; ++b) {
      const int j = nbr[b];
      const double dx = x[3 * j] - xi[0], dy = x[3 * j + 1] - xi[1], dz = x[3 * j + 2] - xi[2];
      const double zeta = std::sqrt(dx * dx + dy * dy + dz * dz);
      const double ex = y[3 * j] - yi[0], ey = y[3 * j + 1] - yi[1], ez = y[3 * j + 2] - yi[2];
      const double len = std::sqrt(ex * ex + ey * ey + ez * ez);
      const double e = len - zeta;
      const double intact = dmg ? 1.0 - dmg[b] : 1.0;
      const double w = omega(zeta, horizon[i]);
      sum += 3.0 * w * intact * zeta * e * volume[j] / m[i];
      double* sb = scratch + 6 * b;
      sb[0] = zeta, sb[1] = e, sb[2] = len, sb[3] = ex, sb[4] = ey, sb[5] = ez;
    }
    theta[i] = sum;
    // Loop 2: forces.
    const double alpha = 15.0 * shear / m[i];
    const double c_theta = sum * (3.0 * bulk / m[i] - alpha / 3.0);
    const double vi = volume[i];
    double deviatoric = 0;
    for (int b = 0; b < count; ++b) {
      const int j = nbr[b];
      const double* sb = scratch + 6 * b;
      const double zeta = sb[0], e = sb[1], len = sb[2];
      const double w = omega(zeta, horizon[i]);
      const double intact = dmg ? 1.0 - dmg[b] : 1.0;
      const double t = intact * (w * c_theta * zeta + intact * w * alpha * e);
      const double s = len > 0.0 ? t / len : 0.0;
      const double bx = s * sb[3], by = s * sb[4], bz = s * sb[5];
      const double vj = volume[j];
      force_density[3 * i] += bx * vj;
      force_density[3 * i + 1] += by * vj;
      force_density[3 * i + 2] += bz * vj;
      force_density[3 * j] -= bx * vi;
      force_density[3 * j + 1] -= by * vi;
      force_density[3 * j + 2] -= bz * vi;
      if (energy) {
        const double ed = e - sum * zeta / 3.0;
        deviatoric += intact * w * ed * ed * vj;
      }
    }
    if (energy) energy[i] = (0.5 * bulk * sum * sum + 0.5 * alpha * deviatoric) * vi;
  }
}

}  // namespace kerf::lps
