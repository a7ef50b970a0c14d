// Test helpers: small Peridigm-like Exodus files written from ExodusData, in scratch folders.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "exodus_reader.hpp"

namespace kerf::diff::test_files {

// A folder of its own for one test's files, removed with everything in it afterwards.
class ScratchDir {
 public:
  ScratchDir();
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  std::string file(const std::string& name) const { return path_ + "/" + name; }
  // Writes `text` to a file of that name and returns its path.
  std::string write_text(const std::string& name, const std::string& text) const;

 private:
  std::string path_;
};

// Writes `data` as Peridigm does: netCDF 64-bit offset, one-node SPHERE elements (connected to
// the node of the same id where there is one), node and element number maps, truth table.
void write_exodus(const std::string& path, const ExodusData& data);

// The value every model variable has, from its name, step (0-based) and entity id only, so
// models that list points in another order or another block layout hold the same values.
double model_value(const std::string& variable, std::size_t step, int64_t id);

// A model with nodes `node_ids` (in that file order), element blocks with ids 1, 2, ... holding
// `block_element_ids` (one point per element, Peridigm style; empty: one block, the node ids),
// `num_steps` steps, the global variable Global_Kinetic_Energy, nodal variables DisplacementX/Y/Z
// and VelocityX, element variables Dilatation and Weighted_Volume.
ExodusData make_model(const std::vector<int64_t>& node_ids, std::size_t num_steps,
                      std::vector<std::vector<int64_t>> block_element_ids = {});

// Index in file order of the node or element with this id (throws if there is none).
std::size_t node_index(const ExodusData& data, int64_t id);
std::size_t element_index(const ExodusData& data, int64_t id);

// A variable of the model by name (throws if there is none).
Variable& variable(std::vector<Variable>& variables, const std::string& name);

}  // namespace kerf::diff::test_files
