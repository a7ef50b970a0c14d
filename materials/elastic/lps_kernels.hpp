#pragma once
// Linear peridynamic solid (LPS; Silling et al. 2007, J. Elasticity 88:151) kernels on raw arrays.
// Bonds are CSR over owned points; positions, volumes and forces span owned + ghost points.
// `Omega` is a functor omega(zeta, horizon); `bond_damage` may be null (no damage model).
#include <cmath>

#include "core/simd.hpp"
#include "core/stretch_breaking.hpp"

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

// Dilatation and force of each point in one visit of its bonds (the force state of i needs only
// theta_i and m_i): a first loop over i's bonds computes theta_i and keeps each bond's deformed
// vector, length and extension in `scratch` (6 doubles per bond, sized for the largest
// neighborhood by the caller); then the force states and the forces are formed from them while
// they are in cache.
// Arithmetic and order are those of Peridigm's elastic.cxx, so results agree bit for bit.
// `breaking` (may be null): a stretch criterion applied to each bond in the first loop, before
// its damage is read (core/stretch_breaking.hpp).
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
                          double* force_density, double* energy, double* scratch,
                          StretchBreaking* breaking = nullptr) {
  for (int i = begin; i < end; ++i) {
    const double* xi = x + 3 * i;
    const double* yi = y + 3 * i;
    const int first = offsets[i], count = offsets[i + 1] - first;
    const int* nbr = neighbors + first;
    const float* dmg = bond_damage ? bond_damage + first : nullptr;
    if (!(m[i] > 0.0)) {
      if (breaking) break_point_bonds(i, offsets, neighbors, x, y, *breaking);
      theta[i] = 0.0;
      if (energy) energy[i] = 0.0;
      continue;
    }
    // Loop 1: bond geometry and dilatation, two bonds at a time so that the square roots and
    // divisions run as packed SSE2 instructions (same IEEE results as the scalar ones); the sum
    // stays in bond order.
    const double mi = m[i], hi = horizon[i];
    double sum = 0.0;
    int b = 0;
    for (; b + 2 <= count; b += 2) {
      const int j0 = nbr[b], j1 = nbr[b + 1];
      const BondPair g = gather_bond_pair(x, y, i, j0, j1);
      const v2d ex = g.ex, ey = g.ey, ez = g.ez;
      const v2d zeta2 = g.dx * g.dx + g.dy * g.dy + g.dz * g.dz, len2 = ex * ex + ey * ey + ez * ez;
      const v2d zeta = sqrt2(zeta2);
      const v2d len = sqrt2(len2);
      const v2d e = len - zeta;
      if (breaking) {
        breaking->apply(first + b, len2[0], zeta2[0]);
        breaking->apply(first + b + 1, len2[1], zeta2[1]);
      }
      const v2d intact = dmg ? v2d{1.0 - dmg[b], 1.0 - dmg[b + 1]} : v2d{1.0, 1.0};
      const v2d w = {omega(zeta[0], hi), omega(zeta[1], hi)};
      const v2d vj = {volume[j0], volume[j1]};
      const v2d term = 3.0 * w * intact * zeta * e * vj / mi;
      sum += term[0];
      sum += term[1];
      for (int l = 0; l < 2; ++l) {
        double* sb = scratch + 6 * (b + l);
        sb[0] = zeta[l], sb[1] = e[l], sb[2] = len[l], sb[3] = ex[l], sb[4] = ey[l], sb[5] = ez[l];
      }
    }
    for (; b < count; ++b) {
      const int j = nbr[b];
      const double dx = x[3 * j] - xi[0], dy = x[3 * j + 1] - xi[1], dz = x[3 * j + 2] - xi[2];
      const double zeta2 = dx * dx + dy * dy + dz * dz, zeta = std::sqrt(zeta2);
      const double ex = y[3 * j] - yi[0], ey = y[3 * j + 1] - yi[1], ez = y[3 * j + 2] - yi[2];
      const double len2 = ex * ex + ey * ey + ez * ez, len = std::sqrt(len2);
      const double e = len - zeta;
      if (breaking) breaking->apply(first + b, len2, zeta2);
      const double intact = dmg ? 1.0 - dmg[b] : 1.0;
      const double w = omega(zeta, hi);
      sum += 3.0 * w * intact * zeta * e * volume[j] / mi;
      double* sb = scratch + 6 * b;
      sb[0] = zeta, sb[1] = e, sb[2] = len, sb[3] = ex, sb[4] = ey, sb[5] = ez;
    }
    theta[i] = sum;
    // Loop 2: forces.
    const double alpha = 15.0 * shear / mi;
    const double c_theta = sum * (3.0 * bulk / mi - alpha / 3.0);
    const double vi = volume[i];
    // The scalar force state over the deformed length, t / |y|, two bonds at a time (packed
    // division); it replaces the length in the scratch slot.
    for (int p = 0; p + 2 <= count; p += 2) {
      double* s0 = scratch + 6 * p;
      double* s1 = s0 + 6;
      const v2d zeta = {s0[0], s1[0]}, e = {s0[1], s1[1]}, len = {s0[2], s1[2]};
      const v2d w = {omega(zeta[0], hi), omega(zeta[1], hi)};
      const v2d intact = dmg ? v2d{1.0 - dmg[p], 1.0 - dmg[p + 1]} : v2d{1.0, 1.0};
      const v2d t = intact * (w * c_theta * zeta + intact * w * alpha * e);
      const v2d safe_len = {len[0] > 0.0 ? len[0] : 1.0, len[1] > 0.0 ? len[1] : 1.0};
      const v2d ratio = t / safe_len;
      s0[2] = len[0] > 0.0 ? ratio[0] : 0.0;
      s1[2] = len[1] > 0.0 ? ratio[1] : 0.0;
    }
    if (count % 2) {
      double* sb = scratch + 6 * (count - 1);
      const double w = omega(sb[0], hi);
      const double intact = dmg ? 1.0 - dmg[count - 1] : 1.0;
      const double t = intact * (w * c_theta * sb[0] + intact * w * alpha * sb[1]);
      sb[2] = sb[2] > 0.0 ? t / sb[2] : 0.0;
    }
    double deviatoric = 0;
    // f_i is accumulated in registers from its current value, bond after bond: the same sums in
    // the same order as adding into memory (no j equals i), without the store-to-load chain.
    double fi0 = force_density[3 * i], fi1 = force_density[3 * i + 1], fi2 = force_density[3 * i + 2];
    for (int b = 0; b < count; ++b) {
      const int j = nbr[b];
      const double* sb = scratch + 6 * b;
      const double s = sb[2];
      const double bx = s * sb[3], by = s * sb[4], bz = s * sb[5];
      const double vj = volume[j];
      fi0 += bx * vj;
      fi1 += by * vj;
      fi2 += bz * vj;
      force_density[3 * j] -= bx * vi;
      force_density[3 * j + 1] -= by * vi;
      force_density[3 * j + 2] -= bz * vi;
      if (energy) {
        const double zeta = sb[0], e = sb[1];
        const double intact = dmg ? 1.0 - dmg[b] : 1.0;
        const double ed = e - sum * zeta / 3.0;
        deviatoric += intact * omega(zeta, hi) * ed * ed * vj;
      }
    }
    force_density[3 * i] = fi0, force_density[3 * i + 1] = fi1, force_density[3 * i + 2] = fi2;
    if (energy) energy[i] = (0.5 * bulk * sum * sum + 0.5 * alpha * deviatoric) * vi;
  }
}

}  // namespace kerf::lps
