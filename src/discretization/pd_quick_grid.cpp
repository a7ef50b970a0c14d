// Peridigm's built-in generators (PdQuickGrid): a tensor-product box of cells, one point at the
// centre of each cell with the cell's volume; x varies fastest, then y, then z; ids from 1.
// Coordinates are accumulated cell by cell (x0 + h/2, then + h) as Peridigm's QuickGrid does, so
// that positions agree with its to the last bit.
#include "core/errors.hpp"
#include "discretization/discretization.hpp"

#include <cmath>

namespace kerf {

namespace {

const char* kBox = "TensorProduct3DMeshGenerator";
const char* kCylinder = "TensorProductCylinderMeshGenerator";

class PdQuickGrid : public Discretization {
 public:
  static ComponentSpec spec() {
    ComponentSpec s("PdQuickGrid", "Peridigm's built-in tensor-product grid generator");
    add_common_discretization_params(s)
        .sublist(kBox, "a box of Nx x Ny x Nz cells, one point at each cell centre")
        .sublist(kCylinder, "a ring (hollow cylinder) of cells along z, one point at each cell centre")
        .optional_string("NeighborhoodType", "Box",
                         "'Box' (Peridigm's default on grids: every cell within the horizon's cell count on each "
                         "axis) or 'Spherical' (|xi| < horizon)",
                         {"Box", "Spherical"});
    return s;
  }
  static ComponentSpec cylinder_spec() {
    return ComponentSpec(kCylinder, "hollow cylinder along z")
        .optional_string("Type", "PdQuickGrid", "generator type")
        .required_double("Inner Radius", "m", "inner radius", 0.0)
        .required_double("Outer Radius", "m", "outer radius", 0.0, true)
        .required_double("Cylinder Length", "m", "length along z", 0.0, true)
        .required_int("Number Points Radius", "cells across the wall", 1)
        .optional_double("Ring Center x", 0.0, "m", "x of the axis")
        .optional_double("Ring Center y", 0.0, "m", "y of the axis")
        .optional_double("Z Origin", 0.0, "m", "lowest z");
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
    if (params.isSublist(kBox) == params.isSublist(kCylinder))
      throw DeckError(path, std::string("give exactly one generator list: ") + kBox + " or " + kCylinder);
    cylinder_ = params.isSublist(kCylinder);
    generator_ = params.sublist(cylinder_ ? kCylinder : kBox);
    (cylinder_ ? cylinder_spec() : box_spec()).check(generator_, join_path(path, cylinder_ ? kCylinder : kBox));
  }

  PointCloud load(const Deck&) const override { return cylinder_ ? cylinder() : box(); }

 private:
  // Cells of equal radial and (near-)equal arc and axial size dr at the mean radius, as Peridigm's
  // cylinder generator: numRays = int(2 pi / (dr / R_mean)) + 1 rays, int(L / dr) + 1 layers.
  // Volume r dr dtheta dz; ids radius fastest, then angle, then z. Unlike Peridigm's, the points
  // are placed around the given ring centre.
  PointCloud cylinder() const {
    const std::string p = join_path(path_, kCylinder);
    const double ri = get_double(generator_, "Inner Radius", p), ro = get_double(generator_, "Outer Radius", p);
    if (!(ro > ri)) throw DeckError(join_path(p, "Outer Radius"), "must be greater than Inner Radius");
    const double length = get_double(generator_, "Cylinder Length", p);
    const long long nr = get_int(generator_, "Number Points Radius", p);
    const double cx = get_double(generator_, "Ring Center x", p), cy = get_double(generator_, "Ring Center y", p);
    const double z0 = get_double(generator_, "Z Origin", p);
    const double dr = (ro - ri) / nr, r_mean = 0.5 * (ri + ro);
    const long long rays = static_cast<long long>(2.0 * M_PI / (dr / r_mean)) + 1;
    const long long layers = static_cast<long long>(length / dr) + 1;
    const double dtheta = 2.0 * M_PI / rays, dz = length / layers;
    PointCloud c;
    c.block_names = {"block_1"};
    for (long long k = 0; k < layers; ++k)
      for (long long j = 0; j < rays; ++j)
        for (long long i = 0; i < nr; ++i) {
          const double r = ri + (i + 0.5) * dr, theta = (j + 0.5) * dtheta;
          c.x.insert(c.x.end(), {cx + r * std::cos(theta), cy + r * std::sin(theta), z0 + (k + 0.5) * dz});
          c.volume.push_back(r * dr * dtheta * dz);
          c.block.push_back(0);
          c.id.push_back(static_cast<long long>(c.volume.size()));
        }
    return c;
  }

  PointCloud box() const {
    const auto& box_ = generator_;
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

  std::string path_;
  bool cylinder_ = false;
  Teuchos::ParameterList generator_;
};

}  // namespace

KERF_REGISTER(Discretization, "PdQuickGrid", PdQuickGrid)

}  // namespace kerf
