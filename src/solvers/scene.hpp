#pragma once
// The assembled problem a solver advances: this rank's points and bonds, the field store, the
// blocks with their material and damage models, the boundary conditions, and the halo.
// Built by the app (src/app/simulation.cpp); solvers see models only through their interfaces.
#include "bc/boundary_condition.hpp"
#include "contact/contact.hpp"
#include "contact/rigid_bodies.hpp"
#include "core/field_store.hpp"
#include "core/halo.hpp"
#include "core/influence_function.hpp"
#include "damage/damage_model.hpp"
#include "discretization/decomposition.hpp"
#include "discretization/point_cloud.hpp"
#include "materials/material.hpp"

#include <mpi.h>

#include <memory>
#include <string>
#include <vector>

namespace kerf {

struct SceneBlock {
  std::string name;          // "block_1"
  int begin = 0, end = 0;    // owned local points
  Material* material = nullptr;
  DamageModel* damage = nullptr;  // may be null
};

class Scene {
 public:
  MPI_Comm comm = MPI_COMM_WORLD;
  int rank = 0, num_ranks = 1;
  PointCloud cloud;              // the whole body (every rank holds it)
  Decomposition dec;             // this rank's share
  std::vector<long long> local_ids;  // 1-based global ids of the local points
  FieldStore fields;
  std::unique_ptr<Halo> halo;
  // Fields that kernels read on ghosts (imported before each force evaluation) and fields they
  // accumulate on ghosts (zeroed before, summed into the owners after): from the field specs.
  std::vector<std::string> halo_fields, summed_fields;
  InfluenceFunction omega;
  std::vector<SceneBlock> blocks;
  // Per block, for one force evaluation: the stretch criterion its material applies in its own
  // bond loop (bond_damage null: none; the damage model's pass ran, or damage is frozen).
  std::vector<StretchBreaking> breaking;
  std::vector<std::unique_ptr<Material>> materials;
  std::vector<std::unique_ptr<DamageModel>> damage_models;
  std::vector<std::unique_ptr<BoundaryCondition>> conditions;
  std::unique_ptr<Contact> contact;  // null when the deck has no Contact list
  std::unique_ptr<RigidBodies> tools;  // null when the deck has no Rigid Bodies list
  double time = 0;  // time of the current positions (solvers set it before evaluating forces)
  // Quasi-static load steps: when > 0, every force evaluation first sets the velocity to the
  // displacement increment of the step over this duration, v = (y - x - u) / rate_dt, and passes it
  // as the time step, so rate-form models (correspondence) see the load step as Peridigm's do.
  double rate_dt = 0;
  // With rate_dt: the displacement the increment is measured from (null: the displacement field,
  // the last converged state of a quasi-static solver; Implicit, which iterates on that field,
  // points it at its copy of the step's start).
  const double* rate_origin = nullptr;
  // Points of this rank the last force evaluation of a load step found inverted (det F <= 0):
  // the state is inadmissible (BlockContext::inverted_points).
  long long inverted_points = 0;
  std::vector<double> horizon_of_cloud;  // every cloud point's horizon (contact needs ghosts')
  bool has_damage = false;
  bool has_body_force = false;
  long long global_bonds = 0;    // directed bonds over all ranks
  double size_squared = 0;       // squared diagonal of the body's bounding box

  BlockContext context(const SceneBlock& b, double dt = 0.0);
  BCState bc_state();

  // Once after allocation: reference fields, weighted volumes etc.
  void initialize_models();
  // y = x + u on owned points.
  void set_current_position();
  // Imports the halo fields (y, set by the solver on owned points, and whatever models declared),
  // updates damage (unless `update_damage` is false: the finite-difference probes of the implicit
  // solvers must not break bonds), then computes the internal force density on owned points (the
  // accumulated fields' ghost contributions summed in), and the contact force density when there
  // is contact or a rigid tool.
  void evaluate_internal_force(double dt, bool update_damage = true);
  // The body force density at time t on owned points (when a condition declares one).
  void compute_body_force(double t);
  // a = (f + f_contact + b) / rho on owned points, with body forces at time t.
  void compute_acceleration(double t);
  // Number of directed bond evaluations one force evaluation performs on this rank.
  size_t local_bonds() const { return dec.bonds.num_bonds(); }
};

}  // namespace kerf
