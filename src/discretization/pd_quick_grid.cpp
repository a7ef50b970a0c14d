// Peridigm's built-in generator (PdQuickGrid): a tensor-product box of cells, one point at the
// centre of each cell with the cell's volume; x varies fastest, then y, then z; ids from 1.
// Coordinates are accumulated cell by cell (x0 + h/2, then + h) as Peridigm's QuickGrid does, so
// that positions agree with its to the last bit.
#include "core/errors.hpp"
#include "discretization/discretization.hpp"

namespace kerf {

namespace {

const char* kBox = "TensorProduct3DMeshGenerator";

class PdQuickGrid : public Discretization {
 public:
  static ComponentSpec spec() {
    ComponentSpec s("PdQuickGrid", "Peridigm's built-in tensor-product grid generator");
    add_common_discretization_params(s)
        .sublist(kBox, "a box of Nx x Ny x Nz cells, one point at each cell centre")
        .optional_string("NeighborhoodType", "Box",
                         "'Box' (Peridigm's default on grids: every cell within the horizon's cell count on each "
                         "axis) or 'Spherical' (|xi| < horizon)",
                         {"Box", "Spherical"});
    return s;
  }
  static ComponentSpec box_spec() {
    return ComponentSpec(kBox, "tensor-product box")
        .optional_string("Type", "PdQuickGrid", "generator type")
        .required_double("X Origin", "m", "lowest x of the box")
        .required_double("Y Origin", "m", "lowest y of the box")
        .required_double("Z Origin", "m", "lowest z of the box")
        .required_double("X Length", "m", "box length in x", 0.0, true)
        .required_double("Y Length", "m", "box length in y", 0.0, true)
        .required_double("Z Length", "m", "box length in z", 0.0, true)
        .required_int("Number Points X", "cells in x", 1)
        .required_int("Number Points Y", "cells in y", 1)
        .required_int("Number Points Z", "cells in z", 1);
  }

  PdQuickGrid(const Teuchos::ParameterList& params, const std::string& path) : path_(path) {
    if (!params.isSublist(kBox))
      throw NotSupported(join_path(path, "(generator)"), "missing " + std::string(kBox),
                         "Kerf's PdQuickGrid generates " + std::string(kBox) + " boxes");
    box_ = params.sublist(kBox);
    box_spec().check(box_, join_path(path, kBox));
  }

  PointCloud load(const Deck&) const override {
    const std::string p = join_path(path_, kBox);
    double origin[3] = {get_double(box_, "X Origin", p), get_double(box_, "Y Origin", p), get_double(box_, "Z Origin", p)};
    double length[3] = {get_double(box_, "X Length", p), get_double(box_, "Y Length", p), get_double(box_, "Z Length", p)};
    long long n[3] = {get_int(box_, "Number Points X", p), get_int(box_, "Number Points Y", p),
                      get_int(box_, "Number Points Z", p)};
    double h[3] = {length[0] / n[0], length[1] / n[1], length[2] / n[2]};
    PointCloud c;
    const long long total = n[0] * n[1] * n[2];
    c.x.reserve(3 * total);
    c.volume.assign(total, h[0] * h[1] * h[2]);
    c.block.assign(total, 0);
    c.id.resize(total);
    c.block_names = {"block_1"};
    double z = origin[2] + h[2] / 2.0;
    for (long long k = 0; k < n[2]; ++k, z += h[2]) {
      double y = origin[1] + h[1] / 2.0;
      for (long long j = 0; j < n[1]; ++j, y += h[1]) {
        double x = origin[0] + h[0] / 2.0;
        for (long long i = 0; i < n[0]; ++i, x += h[0]) c.x.insert(c.x.end(), {x, y, z});
      }
    }
    for (long long g = 0; g < total; ++g) c.id[g] = g + 1;
    c.on_lattice = true;
    for (int d = 0; d < 3; ++d) c.lattice.n[d] = n[d], c.lattice.spacing[d] = h[d];
    return c;
  }

 private:
  std::string path_;
  Teuchos::ParameterList box_;
};

}  // namespace

KERF_REGISTER(Discretization, "PdQuickGrid", PdQuickGrid)

}  // namespace kerf
