#pragma once
// The material interface. A material declares its parameters (spec()), the fields it reads and
// writes (declare_fields), and computes the force density of its block's bonds by calling plain
// kernels on arrays from the field store. Register with KERF_REGISTER(Material, "Deck Name", Class).
#include "core/block_context.hpp"
#include "core/field_store.hpp"
#include "core/registry.hpp"

#include <string>
#include <vector>

namespace kerf {

// Receives a material's tangent, d(force density)/d(current position), one point-row at a time:
// `vals` is 3 rows x (3 * ncols) columns, row-major, for the row point `row` (a local id, owned or
// ghost) and the column points `cols` (local ids). The implicit solvers turn it into the stiffness
// matrix; contributions to the same entry add up.
class TangentSink {
 public:
  virtual ~TangentSink() = default;
  virtual void add(int row, int ncols, const int* cols, const double* vals) = 0;
};

class Material {
 public:
  virtual ~Material() = default;

  // Fields this material always needs (its state, two-state fields, halo needs).
  virtual void declare_fields(FieldStore& fields) const {}
  // Output fields it can compute on request (e.g. Stored_Elastic_Energy). The framework declares
  // the requested ones; the material computes a field only when the store has it.
  virtual std::vector<FieldSpec> optional_outputs() const { return {}; }

  // Once, after the fields are allocated and the reference configuration is set.
  virtual void initialize(const BlockContext& block) {}
  // Adds the internal force density of the block's bonds into Force_Density (owned and ghost
  // entries: the framework sums ghosts into their owners).
  virtual void compute_force(const BlockContext& block) = 0;
  // True when compute_force applies BlockContext::breaking (a stretch criterion) to each bond
  // before the bond's damage is used (core/stretch_breaking.hpp): the damage model's own pass
  // over the bonds is then skipped.
  virtual bool breaks_bonds_by_stretch() const { return false; }

  // Analytic tangent (implicit solvers). `reach`: 1 when a point's force depends only on its
  // neighbors' positions (bond-based), 2 when also on its neighbors' neighbors (state-based).
  virtual bool has_tangent() const { return false; }
  virtual int tangent_reach() const { return 2; }
  // Adds d f / d y of the block's bonds at the current positions (after compute_force's state,
  // e.g. damage, is current) into `sink`.
  virtual void add_tangent(const BlockContext& block, TangentSink& sink) {}
  // Matrix-free forms of the same tangent. apply_tangent: out += (d f / d y) w, with `w` and `out`
  // over local points (3 per point; w valid on ghosts, ghost entries of out summed into their owners
  // by the framework). add_tangent_diagonal: the 3 x 3 diagonal blocks of d f / d y (9 per local
  // point, row-major), likewise summed.
  virtual void apply_tangent(const BlockContext& block, const double* w, double* out) {}
  // Freezes the tangent at the current state: apply_tangent may use it until the next call (so a
  // Krylov solve need not recompute the geometry for every product).
  virtual void linearize(const BlockContext& block) {}
  virtual void add_tangent_diagonal(const BlockContext& block, double* diagonal) {}

  // True for rate-form models (correspondence): their stress update integrates the velocity
  // gradient over the step, so a solver must supply a velocity consistent with the step.
  virtual bool rate_form() const { return false; }
  // Bytes this model keeps on this rank in arrays over bonds, beyond the field store (a cache of
  // reference quantities, a frozen tangent): the run summary's bytes per bond include them.
  virtual double bond_bytes() const { return 0.0; }

  virtual double density() const = 0;
  // Bulk modulus for the Silling-Askari stable time step estimate.
  virtual double bulk_modulus() const = 0;
};

}  // namespace kerf
