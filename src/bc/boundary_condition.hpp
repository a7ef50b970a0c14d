#pragma once
// Boundary and initial conditions on a set of owned points. Register with
// KERF_REGISTER(BoundaryCondition, "Deck Type", Class); the deck's "Type" picks the class.
#include "core/expression.hpp"
#include "core/registry.hpp"

#include <vector>

namespace kerf {

// The arrays a condition acts on (owned points; vectors interleaved x,y,z).
struct BCState {
  const double* x = nullptr;    // reference coordinates
  double* u = nullptr;          // displacement
  double* v = nullptr;          // velocity
  double* a = nullptr;          // acceleration
  double* body_force = nullptr; // body force density (N/m^3), null when no condition declares one
};

class BoundaryCondition {
 public:
  virtual ~BoundaryCondition() = default;
  // The owned points the condition applies to (resolved by the framework from Node Set / Block).
  void bind(std::vector<int> points) { points_ = std::move(points); }
  const std::vector<int>& points() const { return points_; }

  // True for conditions that need a body-force array.
  virtual bool needs_body_force() const { return false; }
  // At the initial time, before the first force evaluation.
  virtual void apply_initial(BCState& s, double t0) {}
  // Kinematic part of a step from t_old to t_new, before the displacement update: sets the
  // velocity of constrained DOFs so that u + dt v reaches the prescribed value.
  virtual void set_velocity(BCState& s, double t_old, double t_new) {}
  // Implicit solvers: marks the DOFs this condition prescribes (prescribed[3 i + c] = 1) and sets
  // du there to the displacement change over [t_old, t_new] by the same rule as set_velocity.
  virtual void set_displacement_increment(BCState& s, double t_old, double t_new, double* du, char* prescribed) {}
  // Body forces at time t (before accelerations are formed).
  virtual void apply_body_force(BCState& s, double t) {}

 protected:
  std::vector<int> points_;
};

// Parameters every point-set condition takes.
ComponentSpec point_condition_spec(const std::string& type, const std::string& doc, const std::string& unit);

// The usual shape: one coordinate of a vector set to an expression of x, y, z, t.
class CoordinateCondition : public BoundaryCondition {
 public:
  CoordinateCondition(const Teuchos::ParameterList& p, const std::string& path);

 protected:
  double value(const double* x, double t) const { return value_(x[0], x[1], x[2], t); }
  int component_;
  Expression value_;
};

}  // namespace kerf
