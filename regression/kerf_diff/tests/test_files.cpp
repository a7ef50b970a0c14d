#include "test_files.hpp"

#include <exodusII.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <stdexcept>
#include <unordered_map>

namespace kerf::diff::test_files {

ScratchDir::ScratchDir() {
  std::string pattern = (std::filesystem::temp_directory_path() / "kerf_diff_test_XXXXXX").string();
  if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("cannot create " + pattern);
  path_ = pattern;
}

ScratchDir::~ScratchDir() {
  std::error_code ignored;  // a leftover scratch folder must not turn into a crash
  std::filesystem::remove_all(path_, ignored);
}

std::string ScratchDir::write_text(const std::string& name, const std::string& text) const {
  const std::string path = file(name);
  std::ofstream(path) << text;
  return path;
}

namespace {

void check(int status, const std::string& what) {
  if (status != 0) throw std::runtime_error("exodus write failed: " + what);
}

// Exodus 6.02 refuses a count of 0, and ex_put_variable_names takes char* (non-const).
void put_names(int exo, ex_entity_type type, const std::vector<Variable>& variables) {
  if (variables.empty()) return;
  check(ex_put_variable_param(exo, type, static_cast<int>(variables.size())), "variable param");
  std::vector<std::string> names;
  for (const Variable& variable : variables) names.push_back(variable.name);
  std::vector<char*> pointers;
  for (std::string& name : names) pointers.push_back(name.data());
  check(ex_put_variable_names(exo, type, static_cast<int>(names.size()), pointers.data()),
        "variable names");
}

void put_blocks(int exo, const ExodusData& data) {
  std::unordered_map<int64_t, int64_t> node_number;  // id -> 1-based position
  for (std::size_t i = 0; i < data.node_ids.size(); ++i) node_number[data.node_ids[i]] = i + 1;
  std::size_t offset = 0;
  for (const ElementBlock& block : data.blocks) {
    check(ex_put_elem_block(exo, block.id, block.topology.c_str(), block.num_elements, 1, 0),
          "element block");
    std::vector<int64_t> connectivity;
    for (int64_t e = 0; e < block.num_elements; ++e) {
      const auto node = node_number.find(data.element_ids[offset + e]);
      connectivity.push_back(node == node_number.end() ? 1 : node->second);
    }
    if (block.num_elements > 0) check(ex_put_elem_conn(exo, block.id, connectivity.data()), "conn");
    offset += block.num_elements;
  }
}

void put_truth_table(int exo, const ExodusData& data) {
  if (data.element.empty() || data.blocks.empty()) return;
  std::vector<int> table;
  std::size_t offset = 0;
  for (const ElementBlock& block : data.blocks) {
    for (const Variable& variable : data.element) {
      const bool defined =
          variable.defined.empty() || block.num_elements == 0 || variable.defined[offset];
      table.push_back(defined ? 1 : 0);
    }
    offset += block.num_elements;
  }
  check(ex_put_truth_table(exo, EX_ELEM_BLOCK, static_cast<int>(data.blocks.size()),
                           static_cast<int>(data.element.size()), table.data()),
        "truth table");
}

void put_step(int exo, const ExodusData& data, std::size_t step) {
  const int number = static_cast<int>(step + 1);
  check(ex_put_time(exo, number, &data.times[step]), "time");
  std::vector<double> globals;
  for (const Variable& variable : data.global) globals.push_back(variable.values[step][0]);
  if (!globals.empty()) {
    check(ex_put_var(exo, number, EX_GLOBAL, 1, 0, static_cast<int64_t>(globals.size()),
                     globals.data()),
          "global values");
  }
  for (std::size_t var = 0; var < data.nodal.size(); ++var) {
    check(
        ex_put_var(exo, number, EX_NODAL, static_cast<int>(var + 1), 1,
                   static_cast<int64_t>(data.node_ids.size()), data.nodal[var].values[step].data()),
        "nodal values");
  }
  for (std::size_t var = 0; var < data.element.size(); ++var) {
    std::size_t offset = 0;
    for (const ElementBlock& block : data.blocks) {
      const Variable& variable = data.element[var];
      if (block.num_elements > 0 && (variable.defined.empty() || variable.defined[offset])) {
        check(ex_put_var(exo, number, EX_ELEM_BLOCK, static_cast<int>(var + 1), block.id,
                         block.num_elements, variable.values[step].data() + offset),
              "element values");
      }
      offset += block.num_elements;
    }
  }
}

}  // namespace

void write_exodus(const std::string& path, const ExodusData& data) {
  int real_size = sizeof(double);
  int file_real_size = sizeof(double);
  // EX_LARGE_MODEL is netCDF's 64-bit offset format, the one Peridigm writes.
  const int exo = ex_create(path.c_str(), EX_CLOBBER | EX_LARGE_MODEL, &real_size, &file_real_size);
  if (exo < 0) throw std::runtime_error("cannot create " + path);
  ex_set_int64_status(exo, EX_ALL_INT64_API);
  check(ex_put_init(exo, data.title.c_str(), data.dimension,
                    static_cast<int64_t>(data.node_ids.size()),
                    static_cast<int64_t>(data.element_ids.size()),
                    static_cast<int64_t>(data.blocks.size()), 0, 0),
        "init");
  const double* axes[3] = {nullptr, nullptr, nullptr};
  for (int axis = 0; axis < data.dimension; ++axis) axes[axis] = data.coordinates[axis].data();
  if (!data.node_ids.empty()) check(ex_put_coord(exo, axes[0], axes[1], axes[2]), "coordinates");
  put_blocks(exo, data);
  if (!data.node_ids.empty()) check(ex_put_node_num_map(exo, data.node_ids.data()), "node map");
  if (!data.element_ids.empty()) {
    check(ex_put_elem_num_map(exo, data.element_ids.data()), "element map");
  }
  put_names(exo, EX_GLOBAL, data.global);
  put_names(exo, EX_NODAL, data.nodal);
  put_names(exo, EX_ELEM_BLOCK, data.element);
  put_truth_table(exo, data);
  for (std::size_t step = 0; step < data.times.size(); ++step) put_step(exo, data, step);
  check(ex_close(exo), "close");
}

double model_value(const std::string& variable, std::size_t step, int64_t id) {
  const double salt = static_cast<double>(std::hash<std::string>{}(variable) % 97) + 1.0;
  return salt * 0.01 + 0.5 * static_cast<double>(step) + 0.001 * static_cast<double>(id);
}

namespace {

Variable model_variable(const std::string& name, std::size_t num_steps,
                        const std::vector<int64_t>& ids) {
  Variable variable;
  variable.name = name;
  variable.values.assign(num_steps, std::vector<double>(ids.size()));
  for (std::size_t step = 0; step < num_steps; ++step) {
    for (std::size_t i = 0; i < ids.size(); ++i)
      variable.values[step][i] = model_value(name, step, ids[i]);
  }
  return variable;
}

}  // namespace

ExodusData make_model(const std::vector<int64_t>& node_ids, std::size_t num_steps,
                      std::vector<std::vector<int64_t>> block_element_ids) {
  if (block_element_ids.empty()) block_element_ids = {node_ids};
  ExodusData data;
  data.title = "kerf-diff test";
  data.dimension = 3;
  data.node_ids = node_ids;
  for (std::size_t b = 0; b < block_element_ids.size(); ++b) {
    const auto& ids = block_element_ids[b];
    data.blocks.push_back(
        {static_cast<int64_t>(b + 1), "SPHERE", static_cast<int64_t>(ids.size())});
    data.element_ids.insert(data.element_ids.end(), ids.begin(), ids.end());
  }
  data.coordinates.assign(3, std::vector<double>(node_ids.size()));
  for (std::size_t i = 0; i < node_ids.size(); ++i) {
    data.coordinates[0][i] = 0.5 * static_cast<double>(node_ids[i]);
    data.coordinates[1][i] = 0.25 * static_cast<double>(node_ids[i]);
  }
  for (std::size_t step = 0; step < num_steps; ++step)
    data.times.push_back(1.0e-5 * static_cast<double>(step));
  data.global = {model_variable("Global_Kinetic_Energy", num_steps, {0})};
  for (const char* name : {"DisplacementX", "DisplacementY", "DisplacementZ", "VelocityX"}) {
    data.nodal.push_back(model_variable(name, num_steps, node_ids));
  }
  for (const char* name : {"Dilatation", "Weighted_Volume"}) {
    data.element.push_back(model_variable(name, num_steps, data.element_ids));
  }
  return data;
}

namespace {

std::size_t index_of(const std::vector<int64_t>& ids, int64_t id) {
  const auto found = std::find(ids.begin(), ids.end(), id);
  if (found == ids.end()) throw std::runtime_error("no entity with id " + std::to_string(id));
  return static_cast<std::size_t>(found - ids.begin());
}

}  // namespace

std::size_t node_index(const ExodusData& data, int64_t id) { return index_of(data.node_ids, id); }
std::size_t element_index(const ExodusData& data, int64_t id) {
  return index_of(data.element_ids, id);
}

Variable& variable(std::vector<Variable>& variables, const std::string& name) {
  const auto found = std::find_if(variables.begin(), variables.end(),
                                  [&](const Variable& v) { return v.name == name; });
  if (found == variables.end()) throw std::runtime_error("no variable " + name);
  return *found;
}

}  // namespace kerf::diff::test_files
