#pragma once
// The field store: one place for every per-point and per-bond array. Materials, damage models,
// boundary conditions and outputs declare the fields they need; only declared fields are
// allocated, only fields marked `halo` are imported to ghost points, and only fields marked
// `sum_ghosts` are summed back from ghosts to owners. Two-state fields keep N and N+1.
#include <map>
#include <string>
#include <vector>

namespace kerf {

struct FieldSpec {
  std::string name;
  int components = 1;       // 1 scalar, 3 vector (interleaved x,y,z per point)
  bool halo = false;        // kernels read ghost values: import owned -> ghosts before use
  bool sum_ghosts = false;  // kernels write ghost values: export-add ghosts -> owners after use
  bool two_state = false;   // keep a copy at step N besides N+1
  // Single-state but carried from step to step, updated in place (a released point, accumulated
  // ductile damage): a solver that retries a step (a halved load step) restores it with the
  // bond damage.
  bool history = false;
};

class FieldStore {
 public:
  // Declaring the same name twice merges the flags (a field read with halo by anyone is imported).
  void declare(const FieldSpec& spec);
  bool has(const std::string& name) const { return fields_.count(name) != 0; }
  const FieldSpec& spec(const std::string& name) const;
  std::vector<std::string> names() const;
  std::vector<std::string> history_names() const;  // the fields declared `history`

  // Allocates every declared field for `num_points` local points (owned + ghosts), zeroed.
  void allocate(size_t num_points);
  size_t num_points() const { return num_points_; }

  double* get(const std::string& name);  // state N+1 (the current one)
  const double* get(const std::string& name) const;
  double* get_old(const std::string& name);  // state N (two-state fields only)
  // Copies N+1 into N for every two-state field (end of a step).
  void advance_state();
  // Copies N into N+1 for every two-state field (a step abandoned: its trial states are undone).
  void revert_state();

  // Per-bond arrays (aligned with the neighbor list). Float: values in [0,1] or small histories.
  void declare_bond_field(const std::string& name);
  bool has_bond_field(const std::string& name) const { return bond_fields_.count(name) != 0; }
  size_t num_bond_fields() const { return bond_fields_.size(); }
  std::vector<std::string> bond_field_names() const;
  void allocate_bonds(size_t num_bonds);
  float* bond(const std::string& name);
  const float* bond(const std::string& name) const;

  size_t bytes() const;  // memory held, for the run summary

 private:
  struct Field {
    FieldSpec spec;
    std::vector<double> now, old;
  };
  std::map<std::string, Field> fields_;
  std::map<std::string, std::vector<float>> bond_fields_;
  size_t num_points_ = 0;
  size_t num_bonds_ = 0;

  Field& field(const std::string& name);
  const Field& field(const std::string& name) const;
};

// Names of the fields the core itself owns.
namespace field {
inline const std::string coordinates = "Coordinates";  // reference positions x
inline const std::string volume = "Volume";
inline const std::string horizon = "Horizon";
inline const std::string displacement = "Displacement";
inline const std::string current_position = "Current_Position";  // y = x + u, halo
inline const std::string velocity = "Velocity";
inline const std::string acceleration = "Acceleration";
inline const std::string force_density = "Force_Density";  // internal force per unit volume
inline const std::string body_force = "Body_Force";
inline const std::string density = "Density";
inline const std::string damage = "Damage";
inline const std::string bond_damage = "Bond_Damage";
// 1 on points where a boundary condition prescribes a displacement component, else 0; filled by
// the framework before the models initialize, only when a model declares it.
inline const std::string essential_boundary = "Essential_Boundary";
// A damage model's continuum degradation of the stress (1 - D per point, 1 intact), declared by
// the damage models that soften (Johnson Cook with Degradation) and applied by the rate-form
// (correspondence) materials.
inline const std::string stress_degradation = "Stress_Degradation";
}  // namespace field

}  // namespace kerf
