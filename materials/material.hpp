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

  virtual double density() const = 0;
  // Bulk modulus for the Silling-Askari stable time step estimate.
  virtual double bulk_modulus() const = 0;
};

}  // namespace kerf
