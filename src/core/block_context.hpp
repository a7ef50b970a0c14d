#pragma once
// What a material or damage model works on: the owned points of one block, their bonds (CSR), the
// field store and the run's influence function. Built by the framework; models only read it.
#include "core/field_store.hpp"
#include "core/influence_function.hpp"

namespace kerf {

struct BlockContext {
  int begin = 0, end = 0;              // owned local points of this block
  const int* offsets = nullptr;        // bonds of point i: [offsets[i], offsets[i+1])
  const int* neighbors = nullptr;      // local ids (owned or ghost)
  int num_owned = 0, num_local = 0;
  FieldStore* fields = nullptr;
  const InfluenceFunction* omega = nullptr;
  double dt = 0.0;                     // current time step (rate-dependent models)
};

}  // namespace kerf
