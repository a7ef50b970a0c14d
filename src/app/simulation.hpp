#pragma once
// The simulation: reads and checks the whole deck, builds the scene, runs the solver lists in
// order and writes the outputs. The only place that knows every part.
#include "core/deck.hpp"
#include "discretization/discretization.hpp"
#include "io/block_data.hpp"
#include "io/exodus_output.hpp"
#include "solvers/checkpointer.hpp"
#include "solvers/scene.hpp"
#include "solvers/solver.hpp"

#include <optional>

#include <memory>
#include <string>
#include <vector>

namespace kerf {

struct RunOptions {
  bool quiet = false;
  bool check_only = false;     // validate the deck (and mesh) and stop
  std::string output_dir;      // where output files go (default: the current directory)
  bool restart = false;        // --restart: resume from the newest checkpoint (there must be one)
  bool fresh = false;          // --fresh: ignore and remove existing checkpoints
};

class Simulation {
 public:
  Simulation(const Deck& deck, const RunOptions& options, MPI_Comm comm);
  ~Simulation();
  // Checks everything and builds the scene; throws DeckError / NotSupported before any output.
  void setup();
  // Runs every solver list in order.
  void run();
  Scene& scene() { return *scene_; }
  const std::vector<std::unique_ptr<ExodusOutput>>& outputs() const { return outputs_; }

 private:
  struct SolverList {
    std::string path;
    std::unique_ptr<Solver> solver;
    double initial_time = 0, final_time = 0;
    bool initialize_predictor = false;
  };
  struct OutputList {
    std::string file;
    int frequency = 1;
    int first_record = 1, last_record = 1;
    std::vector<const OutputVariable*> variables;
  };

  void check_top_level();
  void build_models();
  void build_solvers_and_outputs();
  void build_scene();
  RunIdentity identity() const;
  void open_outputs();

  Deck deck_;
  RunOptions options_;
  MPI_Comm comm_;
  int rank_ = 0;
  std::unique_ptr<Scene> scene_;
  std::unique_ptr<Discretization> discretization_;
  std::map<std::string, Material*> material_by_name_;
  std::map<std::string, DamageModel*> damage_by_name_;
  std::vector<SolverList> solvers_;
  std::vector<OutputList> output_lists_;
  std::vector<std::unique_ptr<ExodusOutput>> outputs_;
  std::vector<DeckOutputVariable> deck_variables_;  // Compute Class Parameters
  std::vector<std::unique_ptr<OutputVariable>> tool_variables_;  // rigid-body reactions
  CheckpointSettings checkpoint_settings_;
  std::unique_ptr<Checkpointer> checkpointer_;
  std::optional<ResumePoint> resume_;
  double setup_seconds_ = 0, neighbor_seconds_ = 0;
};

// Lists every registered component (for `kerf --help`).
std::string component_catalogue();
// The reference of every component as Markdown (docs/parameters.md).
std::string parameter_reference_markdown();
// The parameter reference of one component by deck name, or "" if none has that name.
std::string component_reference(const std::string& name);

}  // namespace kerf
