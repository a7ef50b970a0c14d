#pragma once
// Rigid tools (the deck's `Rigid Bodies` list, a Kerf extension): analytic shapes (disc cutter,
// cylinder, sphere, half space, wedge) moving on prescribed paths, pressing on the points of the
// blocks they touch with a penalty on penetration and Coulomb friction.
//
// A point stands for its cell, a ball of radius r_i = cbrt(V_i) / 2 here, so the body's surface
// meets the tool. For a point whose ball is inside a tool (phi = signed distance - r_i < 0,
// outward normal n at the nearest surface point) the force density is  f = k (-phi) n  +  friction.
// Friction Model "Velocity" (the default): mu N against the point's tangential velocity w relative
// to the tool surface, capped at rho |w| / dt, the force that stops it within one step (without the
// cap an explicit step overshoots and the sliding direction flips every step). Below
// |w| = mu N dt / rho (several m/s for rock under a disc cutter) the cap binds and the friction is a
// viscosity rho / dt: it scales with the sliding speed, so it is rate-dependent where it binds
// (under the LCM scene's disc it hardly does: input_decks/lcm_disc_cutter/README.md).
// Friction Model "Stick Slip": a penalty on the tangential slip with a Coulomb bound (explicit
// codes' penalty friction, Cundall & Strack's): each point in contact carries its elastic slip g (a
// history field, `<Tool>_Tangential_Slip`), kept on the current tangent plane and advanced by
// g += w dt; the friction is -k g while k |g| <= mu k |phi| (stick), and mu k |phi| along -g once
// it would exceed that, g shrunk to the bound (slip). It depends on how far a point has slid, not
// how fast: a sliding contact drags with mu N at any speed and a stuck one holds without creeping.
// Its tangential stiffness is the normal penalty k unless `Elastic Slip` gamma is given (Abaqus's
// "maximum elastic slip"): then mu k |phi| / gamma, at most k, so a point slides once it has
// slipped gamma. The penalty's own elastic slip, mu |phi|, is microns: point-scale vibration of
// rock under a disc then sets the friction's direction (input_decks/lcm_disc_cutter/README.md).
// A point leaving the contact forgets its slip. Without a time step (a static evaluation) both
// are mu N against w. The tool's reaction is  F = -sum_i f_i V_i,  M = -sum_i (y_i - c) x f_i V_i.
// Motion: the reference point c(t) follows expressions of t; axisymmetric tools may spin about
// their axis (Angular Velocity, or Rolling: no slip on a surface with the given normal), or turn
// freely under the contact's moment about the axis (Free Spin, I d(omega)/dt = M . a, from the
// Rolling or Angular Velocity rate at the start): a disc cutter on its bearing.
#include "contact/tool_shapes.hpp"
#include "core/expression.hpp"
#include "core/param_spec.hpp"
#include "discretization/point_cloud.hpp"

#include <Teuchos_ParameterList.hpp>
#include <mpi.h>

#include <array>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace kerf {

class Scene;
class FieldStore;

class RigidBodies {
 public:
  static ComponentSpec tool_spec();
  // Checks the list and builds the tools; `output_stem` names the CSV files (STEM_TOOL.csv).
  RigidBodies(Teuchos::ParameterList& list, const std::string& path, const PointCloud& cloud,
              const std::string& output_stem);
  ~RigidBodies();

  size_t size() const { return tools_.size(); }
  const std::string& name(size_t k) const { return tools_[k].name; }
  // Adds the tools' force densities on owned points to `f` (3 per owned point) at time t; keeps
  // this rank's share of each reaction.
  // Each step of an explicit run advances the tools' tangential slip fields, so it calls this
  // once per step.
  void add_force(Scene& scene, double t, double dt, double* f);
  // Declares each frictional tool's tangential slip history field (3 per point).
  void declare_fields(FieldStore& fields) const;
  // The smallest stable step the penalties allow: 2 sqrt(rho / k) over the points a tool touches.
  double penalty_time_step(const Scene& scene) const;
  // This rank's share of component c (0..8, as reaction_names) of tool k's reaction.
  double share(size_t k, int c) const { return tools_[k].reaction[c]; }
  // Collective: the reactions summed over ranks (9 per tool: F, M, then normal, rolling, side).
  std::vector<double> reactions(MPI_Comm comm) const;
  // Whether a tool's CSV row is due at `step`: every Output Frequency steps, or with each Exodus
  // record (`record`) when it is 0; always when forced (an interrupted run's last step); never
  // twice for one step.
  bool csv_due(int step, bool record, bool force) const;
  // Collective bookkeeping, rank 0 writes: one CSV row for each tool that is due (time, Fx, Fy,
  // Fz, Mx, My, Mz, normal, rolling, side; a wedge's named columns are thrust, cutting, side).
  void write_csv(int step, double time, const std::vector<double>& reactions, int rank, bool record, bool force);
  // After a restart at `time`: each CSV keeps its rows up to that time and continues.
  // A freely spinning tool's rate is not in checkpoints: such a run does not restart.
  void resume_at(double time);
  // Tool k's reaction components by name: "<Tool>_Force_X" ... "<Tool>_Moment_Z", then
  // "<Tool>_Normal_Force", "_Rolling_Force", "_Side_Force" (a wedge: "_Thrust_Force",
  // "_Cutting_Force", "_Side_Force").
  std::vector<std::string> reaction_names(size_t k) const;

 private:
  enum class Shape { Disc, Cylinder, Sphere, HalfSpace, Wedge };
  struct Tool {
    std::string name, path;
    Shape shape = Shape::Sphere;
    tool::Profile profile;
    double radius = 0;                 // disc, cylinder, sphere: for rolling and the bounding ball
    double bound = INFINITY;           // points farther than this from c are not touched
    tool::Vec3 axis{0, 0, 1}, e1{1, 0, 0}, e2{0, 1, 0}, normal{0, 0, 1};
    std::vector<Expression> position;  // c(t), 3 expressions of t
    std::unique_ptr<Expression> spin;  // angular velocity about the axis (rad/s), or null
    bool rolling = false;
    bool free_spin = false, spin_started = false;
    double inertia = 0, free_omega = 0;  // Free Spin: moment of inertia and the current rate
    tool::Vec3 rolling_normal{0, 0, 1};
    double stiffness = 0, friction = 0;
    double elastic_slip = 0;           // Stick Slip: slip at which a stuck point's friction reaches mu N (0: mu |phi|)
    std::string slip_field;            // "<Tool>_Tangential_Slip" with Stick Slip friction, else empty
    std::vector<char> touches;         // per mesh block
    double reaction[9] = {0};          // this rank's share at the last evaluation
    std::FILE* csv = nullptr;
    std::string csv_file;
    int csv_frequency = 0;             // steps between CSV rows; 0: with the Exodus records
    int last_row_step = -1;            // the step of the last row (none twice)
    bool row_due(int step, bool record, bool force) const;
  };
  static const std::array<const char*, 3>& component_names(const Tool& t);
  tool::Vec3 centre(const Tool& t, double time) const;
  double distance(const Tool& t, const tool::Vec3& p, tool::Vec3& n) const;  // p relative to c
  std::vector<Tool> tools_;
  // Per owned point: half the width of its cell, cbrt(V) / 2 (the ball the tools touch; the
  // cube root is computed once, not per tool and step).
  std::vector<double> ball_;
  double resume_time_ = -INFINITY;
};

}  // namespace kerf
