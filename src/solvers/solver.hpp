#pragma once
// Solver plugins, chosen by the name of the sublist inside a deck's Solver list ("Verlet", ...).
// Register with KERF_REGISTER(Solver, "Verlet", Class).
#include "core/registry.hpp"
#include "io/exodus_output.hpp"
#include "solvers/checkpointer.hpp"
#include "solvers/scene.hpp"

#include <memory>
#include <vector>

namespace kerf {

// What a solver reports and writes to as it runs.
struct RunControl {
  std::vector<std::unique_ptr<ExodusOutput>>* outputs = nullptr;
  OutputContext output_context;
  bool quiet = false;
  int first_step = 0;          // steps already taken by earlier solver lists
  double initial_time = 0, final_time = 0;
  bool first_solver = true;    // apply initial conditions and write the initial record
  int solver_index = 0;        // this list's place in the deck (checkpoints record it)
  bool initialize_predictor = false;  // start a quasi-static list's predictor from the current velocity
  Checkpointer* checkpoints = nullptr;  // always set by the app; writes only when asked
  // Set when this list continues from a checkpoint: the scene's state is already restored; the
  // solver goes on after resume->solver_step with the checkpoint's time step.
  const RunPosition* resume = nullptr;
  // Filled by the solver:
  long long steps_taken = 0;
  double force_seconds = 0;    // wall time in internal-force evaluation

  RigidBodies* tools = nullptr;  // their reactions go to CSV files (RigidBodies::csv_due)
  MPI_Comm comm = MPI_COMM_WORLD;

  void write_outputs(int step, double time, bool force = false) {
    if (tools) {
      const bool record = exodus_due(step);
      if (tools->csv_due(step, record, force))
        tools->write_csv(step, time, tools->reactions(comm), output_context.rank, record, force);
    }
    for (auto& o : *outputs) o->write(step, time, output_context, force);
  }
  // Whether anything (an Exodus record or a tool's CSV row) is written at `step`.
  bool output_due(int step) const {
    const bool record = exodus_due(step);
    return record || (tools && tools->csv_due(step, record, false));
  }
  bool exodus_due(int step) const {
    for (const auto& o : *outputs)
      if (o->due(step)) return true;
    return false;
  }
};

class Solver {
 public:
  virtual ~Solver() = default;
  virtual void run(Scene& scene, RunControl& control) = 0;
};

// The Silling-Askari stable time step of the scene (minimum over all ranks):
// dt_i = sqrt(2 rho_i / sum_j V_j C_i / |xi_ij|), C_i = 18 K_i / (pi delta_i^4).
double stable_time_step(Scene& scene);

}  // namespace kerf
