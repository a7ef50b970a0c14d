#pragma once
// From the whole point cloud to this rank's share: which points it owns (a Zoltan2 RCB partition),
// which it needs as ghosts (neighbors of owned points owned elsewhere), and the neighbor lists.
//
// Local numbering: owned points first, grouped by block and in Morton (Z-curve) order inside a
// block so that neighbors are near in memory; ghosts after them.
#include "discretization/bond_filters.hpp"
#include "discretization/point_cloud.hpp"

#include <mpi.h>

#include <memory>
#include <vector>

namespace kerf {

// Bonds as CSR over owned points: the neighbors of owned point i are
// neighbors[offsets[i] .. offsets[i+1]), local ids (owned or ghost); per-bond arrays align with it.
struct Neighborhoods {
  std::vector<int> offsets{0};
  std::vector<int> neighbors;
  size_t num_bonds() const { return neighbors.size(); }
};

struct Decomposition {
  int num_owned = 0;
  int num_local = 0;                    // owned + ghosts
  std::vector<long long> cloud_index;   // local point -> index in the PointCloud
  std::vector<int> block_begin;         // owned points of block b: [block_begin[b], block_begin[b+1])
  Neighborhoods bonds;
};

struct NeighborRules {
  const std::vector<double>* horizon = nullptr;  // per cloud point
  const std::vector<std::unique_ptr<BondFilter>>* filters = nullptr;
  bool omit_bonds_between_blocks = false;
  bool spherical_on_lattice = false;  // lattice clouds: |xi| < horizon instead of box neighborhoods
};

// The rank owning each cloud point. Recursive coordinate bisection (Zoltan2); all ranks get the
// same answer. One rank: all zeros, without calling Zoltan2; fewer than 16 points per rank:
// contiguous shares of the points sorted by coordinates (ranks may own none).
std::vector<int> partition_points(const PointCloud& cloud, MPI_Comm comm);

// This rank's points and bonds. j is a neighbor of i when j != i, no bond filter cuts the segment,
// (with the option) both are in the same block, and
//  - in general: |x_j - x_i|^2 <= horizon_i^2 (Peridigm's criterion for meshes);
//  - on a generated lattice (Peridigm's PdQuickGrid): j lies within +-n_a cells of i on each axis
//    a, n_a = round-half-up(horizon_i / spacing_a) capped at the cell count — a box, corners
//    included — or, with spherical_on_lattice, |x_j - x_i|^2 < horizon_i^2.
Decomposition decompose(const PointCloud& cloud, const std::vector<int>& owner, int rank, const NeighborRules& rules);

}  // namespace kerf
