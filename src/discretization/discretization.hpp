#pragma once
// Discretization plugins: each reads or generates the point cloud. Registered by the deck's
// "Discretization/Type" with KERF_REGISTER(Discretization, "Name", Class).
#include "core/deck.hpp"
#include "core/registry.hpp"
#include "discretization/point_cloud.hpp"

namespace kerf {

// Parameters every discretization type accepts (besides its own).
inline ComponentSpec& add_common_discretization_params(ComponentSpec& s) {
  return s.required_string("Type", "discretization type")
      .optional_string("Influence Function", "One",
                       "influence function omega(zeta, horizon): 'One', 'Parabolic Decay', 'Gaussian' or an expression")
      .optional_string("Omit Bonds Between Blocks", "None", "'All': no bonds between points of different blocks",
                       {"None", "All"})
      .sublist("Bond Filters", "planes and disks that cut bonds (pre-cracks)");
}

class Discretization {
 public:
  virtual ~Discretization() = default;
  // Every rank calls this; each gets the whole cloud (partitioning happens afterwards).
  virtual PointCloud load(const Deck& deck) const = 0;
};

}  // namespace kerf
