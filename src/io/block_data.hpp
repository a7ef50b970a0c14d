#pragma once
// Peridigm's `Compute Class Parameters` list: deck-defined global output variables. Kerf has
// `Block_Data` (the sum, minimum or maximum of a point variable over one mesh block, written as a
// global variable named by `Output Label`; a vector's as Output LabelX, Y, Z, componentwise), the
// compute class Peridigm's decks use for per-block energies and reaction forces. Other compute classes are refused as not supported.
#include "io/output_variables.hpp"

#include <Teuchos_ParameterList.hpp>

#include <memory>
#include <string>
#include <vector>

namespace kerf {

ComponentSpec block_data_spec();

// A deck-defined variable; `block` is the mesh block index, set once the mesh is loaded.
struct DeckOutputVariable {
  OutputVariable variable;
  std::string block_name, block_path;
  std::shared_ptr<int> block;
};

// Reads every entry of the `Compute Class Parameters` list (checked; DeckError/NotSupported).
std::vector<DeckOutputVariable> read_compute_classes(Teuchos::ParameterList& list, const std::string& path);

}  // namespace kerf
