#pragma once
// Analytic tangent of the LPS force (lps_kernels.hpp, Silling et al. 2007): d f / d y, emitted per
// point row to a sink. No Trilinos, no allocation (the caller gives scratch).
//
// For owned i with bonds b = (i, j_b): z = |xi|, Y = y_j - y_i, L = |Y|, M = Y/L, e = L - z,
// w = omega(z), d = 1 - damage, V = volumes, m = weighted volume.
//   theta = sum_b 3 w d z e V_j / m                                  (dilatation)
//   t_b   = d (w theta kappa z + d w alpha e),  alpha = 15 mu / m, kappa = 3K/m - alpha/3
//   F_b   = t_b M_b;  f_i += F_b V_j,  f_j -= F_b V_i                   (as lps::dilatation_and_force)
// Derivatives (column point q; de_b/dy_j = M_b, de_b/dy_i = -M_b; dM_b/dy_j = (I - M M^T)/L):
//   g_b  = d theta / d y_{j_b} = (3 w d z V_j / m) M_b,   d theta / d y_i = -sum_b g_b
//   dF_b/dy_q = c1_b M_b (d theta/dy_q)^T + [q = j_b] K_b - [q = i] K_b,
//   c1_b = d w z kappa,  K_b = d^2 w alpha M_b M_b^T + (t_b / L) (I - M_b M_b^T).
// So point i couples every pair among {i, j_1..j_n}: the rows of i and of each j_b get blocks for
// every column in {i, j_1..j_n} (the neighbors-of-neighbors sparsity of state-based models).
#include <algorithm>
#include <cmath>

namespace kerf::lps {

// Scratch doubles the tangent of a point with `n` bonds needs.
inline size_t tangent_scratch_size(int n) { return 9 * static_cast<size_t>(n + 1) * (n + 1) + 12 * static_cast<size_t>(n); }

// Per-bond data of point i's neighborhood in `bond` (12 doubles a bond: z, L, e, w, d, M[3],
// g[3]); returns theta_i.
template <class Omega>
double neighborhood_state(int i, const int* offsets, const int* neighbors, const double* x, const double* y,
                          const double* volume, const float* bond_damage, const double* m, const double* horizon,
                          const Omega& omega, double* bond) {
  const int first = offsets[i], n = offsets[i + 1] - first;
  const double mi = m[i], hi = horizon[i];
  double theta = 0.0;
  for (int b = 0; b < n; ++b) {
    const int j = neighbors[first + b];
    double* s = bond + 12 * b;
    const double dx = x[3 * j] - x[3 * i], dy = x[3 * j + 1] - x[3 * i + 1], dz = x[3 * j + 2] - x[3 * i + 2];
    const double z = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double Y0 = y[3 * j] - y[3 * i], Y1 = y[3 * j + 1] - y[3 * i + 1], Y2 = y[3 * j + 2] - y[3 * i + 2];
    const double L = std::sqrt(Y0 * Y0 + Y1 * Y1 + Y2 * Y2);
    const double d = bond_damage ? 1.0 - bond_damage[first + b] : 1.0;
    const double w = omega(z, hi);
    s[0] = z, s[1] = L, s[2] = L - z, s[3] = w, s[4] = d;
    s[5] = L > 0.0 ? Y0 / L : 0.0, s[6] = L > 0.0 ? Y1 / L : 0.0, s[7] = L > 0.0 ? Y2 / L : 0.0;
    const double gcoef = 3.0 * w * d * z * volume[j] / mi;
    s[8] = gcoef * s[5], s[9] = gcoef * s[6], s[10] = gcoef * s[7];
    theta += 3.0 * w * d * z * s[2] * volume[j] / mi;
  }
  return theta;
}

// The bond-local block K_b = c2 M M^T + (t/L)(I - M M^T) (zero for a bond of zero length).
inline void bond_local_block(const double* s, double theta, double kappa, double alpha, double K[3][3]) {
  const double z = s[0], L = s[1], e = s[2], w = s[3], d = s[4];
  const double* M = s + 5;
  const double t = d * (w * theta * kappa * z + d * w * alpha * e);
  const double c2 = d * d * w * alpha, tl = L > 0.0 ? t / L : 0.0;
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) K[r][k] = L > 0.0 ? c2 * M[r] * M[k] + tl * ((r == k ? 1.0 : 0.0) - M[r] * M[k]) : 0.0;
}

// `Sink` has add(int row, int ncols, const int* cols, const double* vals): vals 3 x 3 ncols
// row-major; `cols` (n + 1 local ids: i, then i's neighbors) is given in `cols_scratch`.
template <class Omega, class Sink>
void tangent(int begin, int end, const int* offsets, const int* neighbors, const double* x, const double* y,
             const double* volume, const float* bond_damage, const double* m, const double* horizon, double bulk,
             double shear, const Omega& omega, double* scratch, int* cols_scratch, Sink& sink) {
  for (int i = begin; i < end; ++i) {
    if (!(m[i] > 0.0)) continue;
    const int first = offsets[i], n = offsets[i + 1] - first;
    const int* nbr = neighbors + first;
    const int w3 = 3 * (n + 1);          // values per component row of one point row
    double* dense = scratch;             // (n + 1) point rows x 3 x w3
    double* bond = scratch + 9 * static_cast<size_t>(n + 1) * (n + 1);  // 12 per bond
    const double mi = m[i], vi = volume[i];
    const double alpha = 15.0 * shear / mi, kappa = 3.0 * bulk / mi - alpha / 3.0;
    const double theta = neighborhood_state(i, offsets, neighbors, x, y, volume, bond_damage, m, horizon, omega, bond);
    // g of every column point: column 0 is i itself.
    double g0[3] = {0.0, 0.0, 0.0};
    for (int b = 0; b < n; ++b)
      for (int k = 0; k < 3; ++k) g0[k] -= bond[12 * b + 8 + k];
    auto gcol = [&](int c, int k) { return c == 0 ? g0[k] : bond[12 * (c - 1) + 8 + k]; };
    // Dilatation part: row i gets a (x) g_c with a = sum_b V_j c1_b M_b; row j_b gets -V_i c1_b M_b (x) g_c.
    double a[3] = {0.0, 0.0, 0.0};
    for (int b = 0; b < n; ++b) {
      const double* s = bond + 12 * b;
      const double c1 = s[4] * s[3] * s[0] * kappa;
      const double* Mb = s + 5;
      const double vj = volume[nbr[b]];
      for (int k = 0; k < 3; ++k) a[k] += vj * c1 * Mb[k];
      double* row = dense + static_cast<size_t>(b + 1) * 3 * w3;
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c <= n; ++c)
          for (int k = 0; k < 3; ++k) row[r * w3 + 3 * c + k] = -vi * c1 * Mb[r] * gcol(c, k);
    }
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c <= n; ++c)
        for (int k = 0; k < 3; ++k) dense[r * w3 + 3 * c + k] = a[r] * gcol(c, k);
    // Bond-local part K_b at columns j_b (+) and i (-), rows i (times V_j) and j_b (times -V_i).
    for (int b = 0; b < n; ++b) {
      double K[3][3];
      bond_local_block(bond + 12 * b, theta, kappa, alpha, K);
      const double vj = volume[nbr[b]];
      double* row_b = dense + static_cast<size_t>(b + 1) * 3 * w3;
      for (int r = 0; r < 3; ++r)
        for (int k = 0; k < 3; ++k) {
          dense[r * w3 + 3 * (b + 1) + k] += vj * K[r][k];
          dense[r * w3 + k] -= vj * K[r][k];
          row_b[r * w3 + 3 * (b + 1) + k] -= vi * K[r][k];
          row_b[r * w3 + k] += vi * K[r][k];
        }
    }
    cols_scratch[0] = i;
    for (int b = 0; b < n; ++b) cols_scratch[b + 1] = nbr[b];
    for (int r = 0; r <= n; ++r) sink.add(cols_scratch[r], n + 1, cols_scratch, dense + static_cast<size_t>(r) * 3 * w3);
  }
}

// The 3 x 3 diagonal blocks of d f / d y (9 per point, row-major): point i's neighborhood adds
// a (x) g_0 - sum_b V_j K_b to row i (a = sum_b V_j c1_b M_b, g_0 = -sum_b g_b) and
// -V_i (c1_b M_b (x) g_b + K_b) to each row j_b.
template <class Omega>
void tangent_diagonal(int begin, int end, const int* offsets, const int* neighbors, const double* x, const double* y,
                      const double* volume, const float* bond_damage, const double* m, const double* horizon,
                      double bulk, double shear, const Omega& omega, double* diagonal, double* scratch) {
  for (int i = begin; i < end; ++i) {
    if (!(m[i] > 0.0)) continue;
    const int first = offsets[i], n = offsets[i + 1] - first;
    const int* nbr = neighbors + first;
    const double theta = neighborhood_state(i, offsets, neighbors, x, y, volume, bond_damage, m, horizon, omega, scratch);
    const double alpha = 15.0 * shear / m[i], kappa = 3.0 * bulk / m[i] - alpha / 3.0, vi = volume[i];
    double a[3] = {0.0, 0.0, 0.0}, g0[3] = {0.0, 0.0, 0.0};
    double* di = diagonal + 9 * i;
    for (int b = 0; b < n; ++b) {
      const double* s = scratch + 12 * b;
      const int j = nbr[b];
      const double c1 = s[4] * s[3] * s[0] * kappa;
      double K[3][3];
      bond_local_block(s, theta, kappa, alpha, K);
      double* dj = diagonal + 9 * j;
      for (int r = 0; r < 3; ++r) {
        a[r] += volume[j] * c1 * s[5 + r];
        g0[r] -= s[8 + r];
        for (int k = 0; k < 3; ++k) {
          di[3 * r + k] -= volume[j] * K[r][k];
          dj[3 * r + k] -= vi * (c1 * s[5 + r] * s[8 + k] + K[r][k]);
        }
      }
    }
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) di[3 * r + k] += a[r] * g0[k];
  }
}

// Matrix-free products, out += (d f / d y) w in O(bonds): per owned i,
//   d theta = sum_b g_b . (w_j - w_i),  dF_b = c1_b M_b d theta + K_b (w_j - w_i),
//   out_i += V_j dF_b,  out_j -= V_i dF_b,
// from the tangent frozen at the current state (a Krylov solve applies it many times): 7 doubles
// per bond in `lin` (indexed by bond): M[3], |g| = 3 w d z V_j / m (g = |g| M), c1, c2 - t/L, t/L
// (the last two 0 for a zero-length bond). `scratch`: 12 doubles per bond of the largest
// neighborhood.
constexpr int kLinearized = 7;

template <class Omega>
void tangent_linearize(int begin, int end, const int* offsets, const int* neighbors, const double* x, const double* y,
                       const double* volume, const float* bond_damage, const double* m, const double* horizon,
                       double bulk, double shear, const Omega& omega, double* lin, double* scratch) {
  for (int i = begin; i < end; ++i) {
    const int first = offsets[i], n = offsets[i + 1] - first;
    double* li = lin + kLinearized * static_cast<size_t>(first);
    if (!(m[i] > 0.0)) {
      std::fill(li, li + kLinearized * static_cast<size_t>(n), 0.0);
      continue;
    }
    const double theta = neighborhood_state(i, offsets, neighbors, x, y, volume, bond_damage, m, horizon, omega, scratch);
    const double alpha = 15.0 * shear / m[i], kappa = 3.0 * bulk / m[i] - alpha / 3.0;
    for (int b = 0; b < n; ++b) {
      const double* s = scratch + 12 * b;
      double* l = li + kLinearized * b;
      const double z = s[0], L = s[1], e = s[2], w = s[3], d = s[4];
      l[0] = s[5], l[1] = s[6], l[2] = s[7];
      l[3] = 3.0 * w * d * z * volume[neighbors[first + b]] / m[i];
      l[4] = d * w * z * kappa;
      const double tl = L > 0.0 ? d * (w * theta * kappa * z + d * w * alpha * e) / L : 0.0;
      l[5] = L > 0.0 ? d * d * w * alpha - tl : 0.0;
      l[6] = tl;
    }
  }
}

// out += (d f / d y) w from the frozen tangent (tangent_linearize). `scratch`: one double per
// bond of the largest neighborhood (M . (w_j - w_i), used by both passes).
inline void tangent_apply_linearized(int begin, int end, const int* offsets, const int* neighbors, const double* volume,
                                     const double* lin, const double* w, double* out, double* scratch) {
  for (int i = begin; i < end; ++i) {
    const double vi = volume[i];
    const double wi0 = w[3 * i], wi1 = w[3 * i + 1], wi2 = w[3 * i + 2];
    const int first = offsets[i], n = offsets[i + 1] - first;
    const double* li = lin + kLinearized * static_cast<size_t>(first);
    const int* nbr = neighbors + first;
    double dtheta = 0.0;
    for (int b = 0; b < n; ++b) {
      const double* l = li + kLinearized * b;
      const int j = nbr[b];
      const double md = l[0] * (w[3 * j] - wi0) + l[1] * (w[3 * j + 1] - wi1) + l[2] * (w[3 * j + 2] - wi2);
      scratch[b] = md;
      dtheta += l[3] * md;
    }
    double oi0 = 0.0, oi1 = 0.0, oi2 = 0.0;
    for (int b = 0; b < n; ++b) {
      const double* l = li + kLinearized * b;
      const int j = nbr[b];
      const double d0 = w[3 * j] - wi0, d1 = w[3 * j + 1] - wi1, d2 = w[3 * j + 2] - wi2;
      // dF = c1 M dtheta + c2 M (M.dw) + (t/L)(dw - M (M.dw))
      const double along = l[4] * dtheta + l[5] * scratch[b];
      const double f0 = along * l[0] + l[6] * d0, f1 = along * l[1] + l[6] * d1, f2 = along * l[2] + l[6] * d2;
      const double vj = volume[j];
      oi0 += vj * f0, oi1 += vj * f1, oi2 += vj * f2;
      out[3 * j] -= vi * f0, out[3 * j + 1] -= vi * f1, out[3 * j + 2] -= vi * f2;
    }
    out[3 * i] += oi0, out[3 * i + 1] += oi1, out[3 * i + 2] += oi2;
  }
}

}  // namespace kerf::lps
