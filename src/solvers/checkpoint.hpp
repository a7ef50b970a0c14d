#pragma once
// Checkpoints: everything a run needs to continue, in one netCDF file per checkpoint.
//
// A checkpoint holds every field of the field store on owned points (both states of two-state
// fields), every per-bond field keyed by the bond's two points, the contact models' histories per
// pair keyed by the pair's two points (contact/contact.hpp), the run's position (solver list,
// step, time, time step), how many records each output file had, and fingerprints of the deck's
// sections and of the mesh. Values are stored in the point cloud's order, not by rank, so a
// checkpoint written on P ranks is read on any number of ranks. Each variable carries a 64-bit
// checksum; a checkpoint that fails to open, lacks a variable or fails a checksum is "corrupt"
// and the one before it is used. The format is documented in docs/checkpoints.md; its version is
// the `kerf_checkpoint_format` attribute (kCheckpointFormat).
#include "solvers/scene.hpp"

#include <Teuchos_ParameterList.hpp>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace kerf {

constexpr int kCheckpointFormat = 1;

// Where a run stands: enough for a solver list to continue.
struct RunPosition {
  int solver_index = 0;       // which solver list (0-based, deck order)
  long long solver_step = 0;  // steps completed in that list
  int global_step = 0;        // steps over all lists (what output frequencies count)
  double time = 0;
  double dt = 0;                       // explicit solvers' time step (0 for load steps)
  long long nonlinear_iterations = 0;  // Newton iterations so far (the Nonlinear_Solver_Iterations output)
  long long linear_iterations = 0;     // linear iterations so far (Linear_Solver_Iterations)
};

// What the checkpoint belongs to. Sections are the deck's top-level lists that define the
// physics (all but Solver*, Output*, Restart, Verbose); solver lists are fingerprinted without
// their Final Time (and a quasi-static list's Time Steps and Number of Load Steps), so a finished
// run can be extended by raising it (Peridigm's restart pattern).
struct RunIdentity {
  std::map<std::string, std::uint64_t> sections;
  std::vector<std::uint64_t> solver_lists;
  std::uint64_t mesh = 0;  // ids, coordinates, volumes and blocks of the point cloud
  long long points = 0, bonds = 0;
};

// One output file's state at the checkpoint.
struct OutputMark {
  std::string file;
  int records = 0;    // records written
  int last_step = -1; // step of the last record
};

// 64-bit FNV-1a, for fingerprints and checksums (change detection, not security).
std::uint64_t fnv1a(const void* data, size_t bytes, std::uint64_t seed = 14695981039346656037ull);
// Fingerprint of a parameter list: names sorted, values as text, `skip` names left out at the top.
std::uint64_t fingerprint(const Teuchos::ParameterList& list, const std::vector<std::string>& skip = {});
std::uint64_t mesh_fingerprint(const PointCloud& cloud);
std::string hex(std::uint64_t v);

// Collective. Writes the scene's state to `file` (rank 0 writes: a temporary file, fsync, then
// rename, so `file` is either absent or complete).
void write_checkpoint(const std::string& file, const Scene& scene, const RunPosition& position,
                      const RunIdentity& identity, const std::vector<OutputMark>& outputs);

// A checkpoint's header, read without its data.
struct CheckpointHeader {
  int format = 0;
  std::string kerf_version;
  RunPosition position;
  RunIdentity identity;
  std::vector<OutputMark> outputs;
  int ranks = 0;  // rank count of the run that wrote it
};

// Thrown when a file is not a readable, complete checkpoint (what() says why).
class CorruptCheckpoint : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads a header (any rank, independently). Throws CorruptCheckpoint.
CheckpointHeader read_checkpoint_header(const std::string& file);
// Verifies every variable's checksum (any rank, independently). Throws CorruptCheckpoint.
void verify_checkpoint(const std::string& file);
// Why a checkpoint does not belong to this run ("" when it does): format version, deck sections,
// mesh, neighbor lists or solver lists, in words a user can act on.
std::string checkpoint_mismatch(const CheckpointHeader& header, const RunIdentity& identity);

// Collective. Overwrites the scene's fields with the checkpoint's (fields the checkpoint lacks are
// left as they are; the core's motion fields must be present). Every rank reads the file.
void restore_checkpoint(const std::string& file, Scene& scene);

}  // namespace kerf
