#pragma once
// The damage model interface: updates per-bond damage (Bond_Damage, 0 intact .. 1 broken) of a
// block's bonds before the force evaluation of each step. The framework derives the point
// `Damage` output from it. Register with KERF_REGISTER(DamageModel, "Deck Name", Class).
#include "core/block_context.hpp"
#include "core/field_store.hpp"
#include "core/registry.hpp"
#include "core/stretch_breaking.hpp"

namespace kerf {

class DamageModel {
 public:
  virtual ~DamageModel() = default;
  virtual void declare_fields(FieldStore& fields) const {}
  // Returns how many bonds it broke (contact rebuilds its pair lists when bonds break).
  virtual long long update_bond_damage(const BlockContext& block) = 0;
  // A criterion on each bond's stretch alone (core/stretch_breaking.hpp): a material that can
  // apply it inside its own bond loop does, and update_bond_damage is then not called.
  virtual const StretchLimits* stretch_limits() const { return nullptr; }
};

}  // namespace kerf
