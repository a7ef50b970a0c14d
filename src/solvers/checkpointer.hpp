#pragma once
// When and where checkpoints are written, and which one a run resumes from.
//
// The deck's top-level `Restart` is Peridigm's switch (a bool) or a Kerf list with the folder, an
// interval in steps and/or wall-clock minutes, and how many checkpoints to keep. With it, a
// checkpoint is written at the end of every solver list (Peridigm writes its restart files
// then), at each interval, and on SIGINT/SIGTERM; and a run resumes from the newest usable
// checkpoint in the folder when one exists (Peridigm's behaviour). Without it, SIGINT/SIGTERM
// still write one, and `kerf DECK --restart` resumes from it.
#include "core/param_spec.hpp"
#include "io/exodus_output.hpp"
#include "solvers/checkpoint.hpp"

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace kerf {

struct CheckpointSettings {
  bool enabled = false;         // periodic and end-of-list checkpoints, and resuming
  std::string directory;        // where checkpoint-<step>.nc files go
  long long interval_steps = 0; // every this many steps (0: none)
  double interval_minutes = 0;  // every this many minutes of wall-clock time (0: none)
  int keep = 2;                 // newest checkpoints kept; older ones are removed
};

// The `Restart` list's parameters (for the reference and the deck check).
ComponentSpec restart_spec();
// Reads the top-level `Restart` entry (absent, a bool, or a list). `default_directory` is used
// when the list names none; a relative Directory is taken relative to `output_dir`.
CheckpointSettings read_restart_settings(Teuchos::ParameterList& top, const std::string& default_directory,
                                         const std::string& output_dir);

// The file of the checkpoint at a global step.
std::string checkpoint_file(const std::string& directory, int global_step);
// Checkpoint files in `directory`, newest (highest step) first.
std::vector<std::string> list_checkpoints(const std::string& directory);

// The checkpoint a run continues from: the newest one that opens and passes its checksums.
// Corrupt ones are named on stderr (rank 0) and skipped; a usable one that belongs to another
// deck, mesh or Kerf version is refused with a DeckError saying which. nullopt when the folder
// holds no checkpoint; a RunError when it holds only corrupt ones.
struct ResumePoint {
  std::string file;
  CheckpointHeader header;
};
std::optional<ResumePoint> find_resume_point(const std::string& directory, const RunIdentity& identity, int rank);

class Checkpointer {
 public:
  Checkpointer(CheckpointSettings settings, const Scene& scene,
               const std::vector<std::unique_ptr<ExodusOutput>>& outputs, RunIdentity identity);

  const CheckpointSettings& settings() const { return settings_; }
  bool enabled() const { return settings_.enabled; }
  // After every completed step, on all ranks. `sync_point`: the solver is at a step where the
  // ranks may agree on the wall clock (a collective is allowed). Writes when an interval is due.
  void step_completed(const RunPosition& position, bool sync_point);
  // Collective: writes a checkpoint now (once per step) and prunes old ones; returns its file.
  std::string write(const RunPosition& position);
  // Rank 0: removes every checkpoint in the folder (a fresh start).
  void remove_all() const;
  // After resuming: the resumed checkpoint counts as written.
  void resumed_at(int global_step) { last_step_ = global_step; }
  int written() const { return written_; }
  double seconds() const { return seconds_; }  // wall time spent writing

 private:
  CheckpointSettings settings_;
  const Scene& scene_;
  const std::vector<std::unique_ptr<ExodusOutput>>& outputs_;
  RunIdentity identity_;
  int last_step_ = -1;
  std::string last_file_;
  std::chrono::steady_clock::time_point last_time_;
  int written_ = 0;
  double seconds_ = 0;
};

}  // namespace kerf
