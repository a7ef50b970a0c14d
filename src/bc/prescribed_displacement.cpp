// `Prescribed Displacement`: u(x, t) imposed every step through the velocity of the constrained
// DOFs, as Peridigm does (its value at the initial time is not applied: only its changes are).
#include "bc/boundary_condition.hpp"

namespace kerf {

namespace {

class PrescribedDisplacement : public CoordinateCondition {
 public:
  static ComponentSpec spec() {
    return ComponentSpec(point_condition_spec("Prescribed Displacement", "displacement imposed at every time", "m"));
  }
  using CoordinateCondition::CoordinateCondition;

  // Peridigm's rule: v = (u(t_new) - u(t_old)) / dt; when the prescribed value does not change
  // over the step, v = (u(t_new) - u) / dt, which pulls a drifted DOF back to its value.
  void set_velocity(BCState& s, double t_old, double t_new) override {
    const double inv_dt = 1.0 / (t_new - t_old);
    for (int i : points_) {
      const int k = 3 * i + component_;
      s.v[k] = increment(s, i, t_old, t_new) * inv_dt;
    }
  }
  void set_displacement_increment(BCState& s, double t_old, double t_new, double* du, char* prescribed) override {
    for (int i : points_) {
      const int k = 3 * i + component_;
      du[k] = increment(s, i, t_old, t_new);
      prescribed[k] = 1;
    }
  }

 private:
  double increment(const BCState& s, int i, double t_old, double t_new) const {
    const double* x = s.x + 3 * i;
    const double now = value(x, t_new), before = value(x, t_old);
    const double change = now - before;
    return change != 0.0 ? change : now - s.u[3 * i + component_];
  }
};

}  // namespace

KERF_REGISTER(BoundaryCondition, "Prescribed Displacement", PrescribedDisplacement)

}  // namespace kerf
