// An Exodus II results file read whole into plain structs, the form the comparison works on.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace kerf::diff {

struct ExodusError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct ElementBlock {
  int64_t id = 0;
  std::string topology;  // "SPHERE" for Peridigm's one-point elements
  int64_t num_elements = 0;
};

// One results variable over all time steps.
struct Variable {
  std::string name;
  std::vector<std::vector<double>> values;  // [step][entity]; one entity for a global variable
  // Element variables only: whether the variable exists on each element (from the truth table,
  // by the element's block). Empty: defined everywhere.
  std::vector<bool> defined;
};

struct ExodusData {
  std::string path;
  std::string title;
  int dimension = 0;
  std::vector<int64_t> node_ids;                 // node number map; 1..N where the file has none
  std::vector<ElementBlock> blocks;              // in file order
  std::vector<int64_t> element_ids;              // element number map, blocks one after the other
  std::vector<std::vector<double>> coordinates;  // [axis][node], `dimension` axes
  std::vector<double> times;
  std::vector<Variable> global, nodal, element;
};

// Throws ExodusError when the file cannot be opened or read.
ExodusData read_exodus(const std::string& path);

}  // namespace kerf::diff
