#pragma once
// What a material or damage model works on: the owned points of one block, their bonds (CSR), the
// field store and the run's influence function. Built by the framework; models only read it.
#include "core/field_store.hpp"
#include "core/influence_function.hpp"
#include "core/stretch_breaking.hpp"

namespace kerf {

struct BlockContext {
  int begin = 0, end = 0;              // owned local points of this block
  const int* offsets = nullptr;        // bonds of point i: [offsets[i], offsets[i+1])
  const int* neighbors = nullptr;      // local ids (owned or ghost)
  int num_owned = 0, num_local = 0;
  FieldStore* fields = nullptr;
  const InfluenceFunction* omega = nullptr;
  double dt = 0.0;                     // current time step (rate-dependent models)
  // dt is a quasi-static load step: the user's choice, not a stable explicit time step, so its
  // increments may be of any size (a model's "too large for one step" guard does not apply).
  bool load_step = false;
  // Where a model counts, in a load step, the points the current positions invert (det F <= 0):
  // such a state is inadmissible, and the solver retries the step smaller rather than release
  // them (the Scene's counter for this rank, reset at each force evaluation).
  long long* inverted_points = nullptr;
  // Set for compute_force of a material that breaks_bonds_by_stretch() when the block's damage
  // model is a stretch criterion and damage is updated in this evaluation: the material breaks
  // the bonds as it visits them (null: the damage model's pass already did, or damage is frozen).
  StretchBreaking* breaking = nullptr;
};

}  // namespace kerf
