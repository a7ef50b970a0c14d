#pragma once
// The peridynamic body as the deck's discretization gives it: one point per node (sphere meshes,
// generated grids, text files) or per element (hex/tet/wedge meshes, at the centroid).
#include <map>
#include <string>
#include <vector>

namespace kerf {

struct PointCloud {
  std::vector<double> x;       // reference coordinates, 3 per point
  std::vector<double> volume;  // cell volume
  std::vector<int> block;      // index into block_names
  std::vector<long long> id;   // 1-based global id (the Exodus element id a user sees)
  std::vector<std::string> block_names;  // "block_1", ...: what decks name in "Block Names"
  // Node sets of the mesh, by name, as 0-based point indices.
  std::map<std::string, std::vector<long long>> node_sets;

  // Set by generators that place points on a tensor-product lattice (point index
  // i + j*n[0] + k*n[0]*n[1]); such clouds get Peridigm's box neighborhoods (see decomposition.hpp).
  struct Lattice {
    long long n[3] = {0, 0, 0};
    double spacing[3] = {0, 0, 0};
  };
  bool on_lattice = false;
  Lattice lattice;

  size_t size() const { return volume.size(); }
  int block_index(const std::string& name) const;  // -1 when absent
};

}  // namespace kerf
