#pragma once
// Small pieces the implicit solvers (QuasiStatic, NOXQuasiStatic, Implicit) share.
#include "core/interrupt.hpp"
#include "solvers/solver.hpp"

#include <mpi.h>

#include <chrono>
#include <sstream>
#include <string>

namespace kerf {

// Six significant digits, for log lines and messages.
inline std::string fmt6(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

// The gist of a Trilinos exception: its last non-empty line (the first is a source location).
inline std::string gist(const std::string& text) {
  std::istringstream is(text);
  std::string line, last;
  while (std::getline(is, line))
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  return last.substr(0, 200);
}

// The internal force at the current positions, timed into the run's force seconds.
inline void timed_force(Scene& s, RunControl& rc) {
  const auto start = std::chrono::steady_clock::now();
  s.evaluate_internal_force(0.0);
  rc.force_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// While a solver lets rate-form materials see its steps as load steps (Scene::rate_dt,
// Scene::rate_origin): puts the scene back to plain time steps when the solver leaves, even by
// an exception.
struct RateStepGuard {
  Scene& s;
  ~RateStepGuard() { s.rate_dt = 0.0, s.rate_origin = nullptr; }
};

// True on every rank when any rank has seen SIGINT/SIGTERM (checked once per step).
inline bool any_rank_interrupted(MPI_Comm comm) {
  int mine = interrupt_requested(), any = 0;
  MPI_Allreduce(&mine, &any, 1, MPI_INT, MPI_MAX, comm);
  return any != 0;
}

}  // namespace kerf
