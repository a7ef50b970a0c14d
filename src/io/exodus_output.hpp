#pragma once
// One "Output" list of the deck: an Exodus II file in Peridigm's layout (one node and one SPHERE
// element per point, one element block per deck block, nodal vectors as NameX/Y/Z, element and
// global variables), written every `Output Frequency` steps. Parallel runs are gathered to rank 0
// and written as one file. Each record is flushed as it is written, so a run that stops early
// leaves a readable file holding every completed record.
#include "discretization/point_cloud.hpp"
#include "io/output_variables.hpp"

#include <mpi.h>

#include <limits>
#include <map>
#include <string>
#include <vector>

namespace kerf {

class ExodusOutput {
 public:
  // Records at steps that are multiples of `frequency`, and (Peridigm's output window, counted
  // from 1 at the initial state) with first_record <= step + 1 <= last_record.
  ExodusOutput(std::string file, int frequency, std::vector<const OutputVariable*> variables, int first_record = 1,
               int last_record = std::numeric_limits<int>::max());
  ~ExodusOutput();
  ExodusOutput(const ExodusOutput&) = delete;
  ExodusOutput& operator=(const ExodusOutput&) = delete;

  // Rank 0 creates the file and writes the mesh; collective.
  void open(const PointCloud& cloud, MPI_Comm comm);
  // Collective. Continues an existing file after a restart: keeps its first `records` records
  // (later ones, written after the checkpoint, are dropped by rewriting the file) and appends
  // from there. When the file is missing, holds fewer records or other variables, a new file is
  // opened instead (an existing one is first renamed to NAME.before_restart.e). Returns whether
  // the file was continued.
  bool open_continuing(const PointCloud& cloud, MPI_Comm comm, int records, int last_step);
  // Whether a record is due at `step`.
  bool due(int step) const {
    return frequency_ > 0 && step % frequency_ == 0 && step + 1 >= first_record_ && step + 1 <= last_record_;
  }
  // Collective. Writes a record when one is due at `step`, or when forced.
  void write(int step, double time, const OutputContext& ctx, bool force = false);
  void close();

  const std::string& file() const { return file_; }
  int frequency() const { return frequency_; }
  // Peridigm's "Adaptive output frequency": a quasi-static list that switched to Verlet writes at
  // the Switch to Verlet list's own Output Frequency from then on.
  void set_frequency(int frequency) { frequency_ = frequency; }
  int records() const { return records_; }
  int last_step() const { return last_step_; }

 private:
  void prepare(const PointCloud& cloud, MPI_Comm comm);  // counts, file order (all ranks)
  int create(const std::string& path);                   // rank 0: a new file with the mesh
  std::vector<std::string> names_of(int kind) const;     // variable names as written, by kind
  std::string continue_problem(int exo, int records);    // why `exo` cannot be continued, or ""
  void copy_records(int from, int to, int records);      // rank 0

  const PointCloud* cloud_ = nullptr;
  std::string file_;
  int frequency_;
  int first_record_, last_record_;
  std::vector<const OutputVariable*> vars_;
  MPI_Comm comm_ = MPI_COMM_NULL;
  int rank_ = 0, size_ = 1;
  int exo_ = -1;
  int records_ = 0;
  int last_step_ = -1;
  std::map<long long, int> position_of_id_;  // rank 0: global id -> index in the file
  std::vector<long long> gathered_ids_;      // rank 0: ids in gather order at the last record
  std::vector<int> gathered_position_;       // rank 0: file index of each gathered value
  std::vector<int> block_ids_, block_counts_;
  size_t num_points_ = 0;
  int num_nodal_ = 0, num_element_ = 0, num_global_ = 0;
};

}  // namespace kerf
