#pragma once
// Helpers every material adapter shares: the common parameters, and calling a kernel with the
// influence function resolved once per call (so "One" costs nothing inside the bond loop).
#include "core/block_context.hpp"
#include "core/param_spec.hpp"

namespace kerf {

inline ComponentSpec& add_common_material_params(ComponentSpec& s) {
  return s.required_string("Material Model", "the material model")
      .required_double("Density", "kg/m^3", "mass density", 0.0, true)
      .optional_bool("Apply Automatic Differentiation Jacobian", false,
                     "accepted for Peridigm decks; tangents are chosen by the implicit solver")
      .optional_bool("Verbose", false, "accepted for Peridigm decks");
}

// Calls f(omega) with a functor for the block's influence function.
template <class F>
void with_influence_function(const BlockContext& block, F&& f) {
  const InfluenceFunction& w = *block.omega;
  if (w.kind() == InfluenceFunction::Kind::One) f([](double, double) { return 1.0; });
  else f([&w](double zeta, double horizon) { return w(zeta, horizon); });
}

}  // namespace kerf
