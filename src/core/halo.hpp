#pragma once
// Halo exchange on Tpetra maps: owned points -> ghost copies (import) and ghost contributions ->
// owners (export with ADD). With one rank there are no ghosts and every call returns at once.
#include <mpi.h>

#include <memory>
#include <vector>

namespace kerf {

class Halo {
 public:
  // `local_gids`: global ids of the local points, the first `num_owned` owned, then ghosts.
  Halo(MPI_Comm comm, const std::vector<long long>& local_gids, int num_owned);
  ~Halo();
  Halo(const Halo&) = delete;
  Halo& operator=(const Halo&) = delete;

  bool active() const { return active_; }
  // Overwrites the ghost entries of `data` (interleaved, `components` per point) with the owners' values.
  void import(double* data, int components);
  // Adds the ghost entries of `data` to their owners' entries and zeroes the ghost entries.
  void sum_into_owners(double* data, int components);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  bool active_ = false;
};

}  // namespace kerf
