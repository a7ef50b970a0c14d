// `Body Force`: a force per unit volume (N/m^3) on the points, an expression of x, y, z, t.
#include "bc/boundary_condition.hpp"

namespace kerf {

namespace {

class BodyForce : public CoordinateCondition {
 public:
  static ComponentSpec spec() { return point_condition_spec("Body Force", "body force density", "N/m^3"); }
  using CoordinateCondition::CoordinateCondition;
  bool needs_body_force() const override { return true; }
  void apply_body_force(BCState& s, double t) override {
    for (int i : points_) s.body_force[3 * i + component_] += value(s.x + 3 * i, t);
  }
};

}  // namespace

KERF_REGISTER(BoundaryCondition, "Body Force", BodyForce)

}  // namespace kerf
