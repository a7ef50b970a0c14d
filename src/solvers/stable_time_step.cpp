#include "solvers/solver.hpp"

#include <cmath>
#include <limits>

namespace kerf {

double stable_time_step(Scene& scene) {
  const double* x = scene.fields.get(field::coordinates);
  const double* vol = scene.fields.get(field::volume);
  const double* horizon = scene.fields.get(field::horizon);
  const double* rho = scene.fields.get(field::density);
  const auto& off = scene.dec.bonds.offsets;
  const auto& nbr = scene.dec.bonds.neighbors;
  double dt = std::numeric_limits<double>::max();
  for (const auto& b : scene.blocks) {
    const double bulk = b.material->bulk_modulus();
    for (int i = b.begin; i < b.end; ++i) {
      const double d2 = horizon[i] * horizon[i];
      const double c = 18.0 * bulk / (M_PI * d2 * d2);
      double sum = 0;
      for (int k = off[i]; k < off[i + 1]; ++k) {
        const int j = nbr[k];
        const double dx = x[3 * j] - x[3 * i], dy = x[3 * j + 1] - x[3 * i + 1], dz = x[3 * j + 2] - x[3 * i + 2];
        sum += vol[j] * c / std::sqrt(dx * dx + dy * dy + dz * dz);
      }
      if (sum > 0) dt = std::min(dt, std::sqrt(2.0 * rho[i] / sum));
    }
  }
  double global = dt;
  MPI_Allreduce(&dt, &global, 1, MPI_DOUBLE, MPI_MIN, scene.comm);
  // A tool's penalty is one more spring on the points it touches: the critical steps combine as
  // 1/dt^2 = 1/dt_bonds^2 + 1/dt_penalty^2 (stiffnesses add; dt_penalty = 2 sqrt(rho / k)).
  if (scene.tools) {
    const double pen = scene.tools->penalty_time_step(scene);
    if (std::isfinite(pen))
      global = global == std::numeric_limits<double>::max() ? pen : 1.0 / std::sqrt(1.0 / (global * global) + 1.0 / (pen * pen));
  }
  return global;
}

}  // namespace kerf
