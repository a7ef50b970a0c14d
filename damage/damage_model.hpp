#pragma once
// The damage model interface: updates per-bond damage (Bond_Damage, 0 intact .. 1 broken) of a
// block's bonds before the force evaluation of each step. The framework derives the point
// `Damage` output from it. Register with KERF_REGISTER(DamageModel, "Deck Name", Class).
#include "core/block_context.hpp"
#include "core/field_store.hpp"
#include "core/registry.hpp"

namespace kerf {

class DamageModel {
 public:
  virtual ~DamageModel() = default;
  virtual void declare_fields(FieldStore& fields) const {}
  // Returns how many bonds it broke (contact rebuilds its pair lists when bonds break).
  virtual long long update_bond_damage(const BlockContext& block) = 0;
};

}  // namespace kerf
