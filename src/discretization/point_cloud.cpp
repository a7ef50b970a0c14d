#include "discretization/point_cloud.hpp"

namespace kerf {

int PointCloud::block_index(const std::string& name) const {
  for (size_t b = 0; b < block_names.size(); ++b)
    if (block_names[b] == name) return static_cast<int>(b);
  return -1;
}

}  // namespace kerf
