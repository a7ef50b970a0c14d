// `Initial Velocity` and `Initial Displacement`: set at the initial time.
#include "bc/boundary_condition.hpp"

namespace kerf {

namespace {

class InitialVelocity : public CoordinateCondition {
 public:
  static ComponentSpec spec() { return point_condition_spec("Initial Velocity", "velocity at the initial time", "m/s"); }
  using CoordinateCondition::CoordinateCondition;
  void apply_initial(BCState& s, double t0) override {
    for (int i : points_) s.v[3 * i + component_] = value(s.x + 3 * i, t0);
  }
};

class InitialDisplacement : public CoordinateCondition {
 public:
  static ComponentSpec spec() {
    return point_condition_spec("Initial Displacement", "displacement at the initial time", "m");
  }
  using CoordinateCondition::CoordinateCondition;
  void apply_initial(BCState& s, double t0) override {
    for (int i : points_) s.u[3 * i + component_] = value(s.x + 3 * i, t0);
  }
};

}  // namespace

KERF_REGISTER(BoundaryCondition, "Initial Velocity", InitialVelocity)
KERF_REGISTER(BoundaryCondition, "Initial Displacement", InitialDisplacement)

}  // namespace kerf
