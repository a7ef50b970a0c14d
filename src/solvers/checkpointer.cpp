#include "solvers/checkpointer.hpp"

#include "core/errors.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>

namespace kerf {

namespace fs = std::filesystem;

ComponentSpec restart_spec() {
  return ComponentSpec("Restart",
                       "checkpoints and resuming: `Restart: true` (Peridigm's switch) or this list; see docs/checkpoints.md")
      .optional_string("Directory", "", "folder of the checkpoint files (default: DECK.restart beside the outputs)")
      .optional_int("Interval Steps", 0, "write a checkpoint every this many steps (0: only at the end of each solver list)")
      .optional_double("Interval Minutes", 0.0, "min", "also write one every this many minutes of wall-clock time (0: never)",
                       0.0)
      .optional_int("Keep", 2, "newest checkpoints kept; older ones are removed", 1);
}

CheckpointSettings read_restart_settings(Teuchos::ParameterList& top, const std::string& default_directory,
                                         const std::string& output_dir) {
  CheckpointSettings s;
  s.directory = default_directory;
  if (!top.isParameter("Restart")) return s;
  if (top.isSublist("Restart")) {
    Teuchos::ParameterList& r = top.sublist("Restart");
    restart_spec().check(r, "Restart");
    s.enabled = true;
    const std::string dir = get_string(r, "Directory", "Restart");
    if (!dir.empty()) s.directory = dir[0] == '/' || output_dir.empty() ? dir : output_dir + "/" + dir;
    s.interval_steps = get_int(r, "Interval Steps", "Restart");
    s.interval_minutes = get_double(r, "Interval Minutes", "Restart");
    s.keep = get_int(r, "Keep", "Restart");
    return s;
  }
  // Peridigm's form. Peridigm turns restarts on whatever the value; Kerf honours `false`.
  try {
    s.enabled = get_bool(top, "Restart", "");
  } catch (const DeckError&) {
    throw DeckError("Restart", "expected true/false (Peridigm's switch) or a list with " +
                                   std::string("Directory, Interval Steps, Interval Minutes, Keep"));
  }
  return s;
}

std::string checkpoint_file(const std::string& directory, int global_step) {
  char name[64];
  std::snprintf(name, sizeof name, "checkpoint-%09d.nc", global_step);
  return (fs::path(directory) / name).string();
}

std::vector<std::string> list_checkpoints(const std::string& directory) {
  std::vector<std::string> files;
  std::error_code ec;
  if (!fs::is_directory(directory, ec)) return files;
  for (const auto& e : fs::directory_iterator(directory, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("checkpoint-", 0) == 0 && name.size() > 14 && name.compare(name.size() - 3, 3, ".nc") == 0)
      files.push_back(e.path().string());
  }
  // Zero-padded steps: the names sort by step.
  std::sort(files.rbegin(), files.rend());
  return files;
}

std::optional<ResumePoint> find_resume_point(const std::string& directory, const RunIdentity& identity, int rank) {
  const std::vector<std::string> files = list_checkpoints(directory);
  if (files.empty()) return std::nullopt;
  std::string corrupt;
  for (const auto& file : files) {
    try {
      ResumePoint p{file, read_checkpoint_header(file)};
      const std::string mismatch = checkpoint_mismatch(p.header, identity);
      if (!mismatch.empty())
        throw DeckError("Restart", "cannot resume from " + file + ": " + mismatch +
                                       ". Run with --fresh to start over (this removes the folder's checkpoints)");
      verify_checkpoint(file);
      return p;
    } catch (const CorruptCheckpoint& e) {
      if (rank == 0) std::fprintf(stderr, "kerf: skipping corrupt checkpoint: %s\n", e.what());
      corrupt += std::string("\n  ") + e.what();
    }
  }
  throw RunError("no usable checkpoint in " + directory + ":" + corrupt);
}

Checkpointer::Checkpointer(CheckpointSettings settings, const Scene& scene,
                           const std::vector<std::unique_ptr<ExodusOutput>>& outputs, RunIdentity identity)
    : settings_(std::move(settings)), scene_(scene), outputs_(outputs), identity_(std::move(identity)),
      last_time_(std::chrono::steady_clock::now()) {}

void Checkpointer::step_completed(const RunPosition& pos, bool sync_point) {
  if (!settings_.enabled) return;
  bool due = settings_.interval_steps > 0 && pos.global_step % settings_.interval_steps == 0;
  if (!due && settings_.interval_minutes > 0 && sync_point) {
    // Rank 0's clock decides, so every rank writes the same checkpoint.
    int late = std::chrono::duration<double>(std::chrono::steady_clock::now() - last_time_).count() >=
               60.0 * settings_.interval_minutes;
    if (scene_.num_ranks > 1) MPI_Bcast(&late, 1, MPI_INT, 0, scene_.comm);
    due = late != 0;
  }
  if (due) write(pos);
}

std::string Checkpointer::write(const RunPosition& pos) {
  if (pos.global_step == last_step_) return last_file_;
  const std::string file = checkpoint_file(settings_.directory, pos.global_step);
  std::vector<OutputMark> marks;
  for (const auto& o : outputs_) marks.push_back({o->file(), o->records(), o->last_step()});
  if (scene_.rank == 0) {
    std::error_code ec;
    fs::create_directories(settings_.directory, ec);
    if (!fs::is_directory(settings_.directory))
      throw RunError("cannot create the checkpoint folder '" + settings_.directory + "'");
    // A write cut short (kill -9) leaves only a temporary file: never read, removed here.
    for (const auto& e : fs::directory_iterator(settings_.directory, ec))
      if (e.path().extension() == ".tmp") fs::remove(e.path(), ec);
  }
  const auto start = std::chrono::steady_clock::now();
  write_checkpoint(file, scene_, pos, identity_, marks);
  last_step_ = pos.global_step;
  last_file_ = file;
  last_time_ = std::chrono::steady_clock::now();
  ++written_;
  seconds_ += std::chrono::duration<double>(last_time_ - start).count();
  if (scene_.rank == 0) {
    const std::vector<std::string> files = list_checkpoints(settings_.directory);
    for (size_t k = static_cast<size_t>(settings_.keep); k < files.size(); ++k) fs::remove(files[k]);
  }
  return file;
}

void Checkpointer::remove_all() const {
  for (const auto& f : list_checkpoints(settings_.directory)) fs::remove(f);
}

}  // namespace kerf
