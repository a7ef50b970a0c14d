#include "exodus_reader.hpp"

#include <exodusII.h>

#include <algorithm>
#include <cctype>
#include <numeric>

namespace kerf::diff {

namespace {

// Closes the file however reading ends.
class ExodusFile {
 public:
  explicit ExodusFile(const std::string& path) : path_(path) {
    int real_size = sizeof(double);  // have the library convert float files to double
    int file_real_size = 0;
    float version = 0.0f;
    id_ = ex_open(path.c_str(), EX_READ, &real_size, &file_real_size, &version);
    if (id_ < 0) throw ExodusError("cannot open \"" + path + "\" as an Exodus II file");
    // 64-bit ids, maps and counts through the API whatever the file stores.
    ex_set_int64_status(id_, EX_ALL_INT64_API);
  }
  ~ExodusFile() { ex_close(id_); }
  ExodusFile(const ExodusFile&) = delete;
  ExodusFile& operator=(const ExodusFile&) = delete;

  int id() const { return id_; }

  // Exodus 6.02 returns a positive warning, not an error, for some failed reads (a variable
  // index out of range, for one), so only zero counts as success.
  void check(int status, const std::string& what) const {
    if (status != 0) {
      throw ExodusError("\"" + path_ + "\": cannot read " + what + " (exodus status " +
                        std::to_string(status) + ")");
    }
  }

 private:
  std::string path_;
  int id_ = -1;
};

// Names are cut at the first NUL (Peridigm leaves garbage after it) and trailing blanks dropped.
std::string clean_name(const char* raw) {
  std::string name(raw);
  while (!name.empty() && std::isspace(static_cast<unsigned char>(name.back()))) name.pop_back();
  return name;
}

std::vector<std::string> variable_names(const ExodusFile& file, ex_entity_type type,
                                        const char* kind) {
  int count = 0;
  file.check(ex_get_variable_param(file.id(), type, &count), std::string(kind) + " variable count");
  if (count == 0) return {};
  // Read names at the length the file allows; the library's default (32) would cut longer ones.
  const int length = static_cast<int>(std::max<int64_t>(
      ex_inquire_int(file.id(), EX_INQ_DB_MAX_ALLOWED_NAME_LENGTH), MAX_NAME_LENGTH));
  ex_set_max_name_length(file.id(), length);
  std::vector<std::vector<char>> buffers(count, std::vector<char>(length + 1, '\0'));
  std::vector<char*> pointers;
  for (auto& buffer : buffers) pointers.push_back(buffer.data());
  file.check(ex_get_variable_names(file.id(), type, count, pointers.data()),
             std::string(kind) + " variable names");
  std::vector<std::string> names;
  for (const auto& buffer : buffers) names.push_back(clean_name(buffer.data()));
  return names;
}

std::vector<int64_t> id_map(const ExodusFile& file, ex_entity_type map_type, int64_t count) {
  std::vector<int64_t> ids(count);
  if (count == 0) return ids;
  // Without a map in the file, entities are numbered 1..N (exodiff's convention too).
  if (ex_get_id_map(file.id(), map_type, ids.data()) < 0) std::iota(ids.begin(), ids.end(), 1);
  return ids;
}

void read_coordinates(const ExodusFile& file, int64_t num_nodes, ExodusData& data) {
  data.coordinates.assign(data.dimension, std::vector<double>(num_nodes));
  if (num_nodes == 0) return;
  double* axes[3] = {nullptr, nullptr, nullptr};  // null: axis not read
  for (int axis = 0; axis < data.dimension; ++axis) axes[axis] = data.coordinates[axis].data();
  file.check(ex_get_coord(file.id(), axes[0], axes[1], axes[2]), "coordinates");
}

void read_blocks(const ExodusFile& file, int64_t num_blocks, ExodusData& data) {
  std::vector<int64_t> ids(num_blocks);
  if (num_blocks > 0) file.check(ex_get_ids(file.id(), EX_ELEM_BLOCK, ids.data()), "block ids");
  for (int64_t id : ids) {
    ex_block block{};
    block.id = id;
    block.type = EX_ELEM_BLOCK;
    file.check(ex_get_block_param(file.id(), &block), "block " + std::to_string(id));
    data.blocks.push_back({id, clean_name(block.topology), block.num_entry});
  }
}

// Element values are placed by block offsets into element-id order, so the two must agree.
void check_block_sizes(const ExodusData& data) {
  int64_t total = 0;
  for (const ElementBlock& block : data.blocks) total += block.num_elements;
  if (total != static_cast<int64_t>(data.element_ids.size())) {
    throw ExodusError("\"" + data.path + "\": blocks hold " + std::to_string(total) +
                      " elements but the header says " + std::to_string(data.element_ids.size()));
  }
}

void read_global_values(const ExodusFile& file, ExodusData& data) {
  for (auto& variable : data.global) variable.values.assign(data.times.size(), {0.0});
  std::vector<double> at_step(data.global.size());
  for (std::size_t step = 0; step < data.times.size() && !data.global.empty(); ++step) {
    file.check(ex_get_var(file.id(), static_cast<int>(step + 1), EX_GLOBAL, 1, 0,
                          static_cast<int64_t>(at_step.size()), at_step.data()),
               "global variables at step " + std::to_string(step + 1));
    for (std::size_t var = 0; var < data.global.size(); ++var) {
      data.global[var].values[step][0] = at_step[var];
    }
  }
}

void read_nodal_values(const ExodusFile& file, int64_t num_nodes, ExodusData& data) {
  for (std::size_t var = 0; var < data.nodal.size(); ++var) {
    Variable& variable = data.nodal[var];
    variable.values.assign(data.times.size(), std::vector<double>(num_nodes));
    for (std::size_t step = 0; step < data.times.size() && num_nodes > 0; ++step) {
      file.check(ex_get_var(file.id(), static_cast<int>(step + 1), EX_NODAL,
                            static_cast<int>(var + 1), 1, num_nodes, variable.values[step].data()),
                 "nodal variable \"" + variable.name + "\" at step " + std::to_string(step + 1));
    }
  }
}

// Element values are laid out in file order (block after block), like the element id map;
// where the truth table leaves a variable off a block, those elements are marked undefined.
void read_element_values(const ExodusFile& file, ExodusData& data) {
  const std::size_t num_vars = data.element.size();
  const std::size_t num_blocks = data.blocks.size();
  if (num_vars == 0) return;
  std::vector<int> truth(num_blocks * num_vars, 1);
  if (num_blocks > 0) {
    file.check(ex_get_truth_table(file.id(), EX_ELEM_BLOCK, static_cast<int>(num_blocks),
                                  static_cast<int>(num_vars), truth.data()),
               "element variable truth table");
  }
  const std::size_t num_elements = data.element_ids.size();
  for (std::size_t var = 0; var < num_vars; ++var) {
    Variable& variable = data.element[var];
    variable.values.assign(data.times.size(), std::vector<double>(num_elements, 0.0));
    variable.defined.assign(num_elements, false);
    std::size_t offset = 0;
    for (std::size_t block = 0; block < num_blocks; ++block) {
      const ElementBlock& info = data.blocks[block];
      if (truth[block * num_vars + var] != 0 && info.num_elements > 0) {
        std::fill_n(variable.defined.begin() + offset, info.num_elements, true);
        for (std::size_t step = 0; step < data.times.size(); ++step) {
          file.check(ex_get_var(file.id(), static_cast<int>(step + 1), EX_ELEM_BLOCK,
                                static_cast<int>(var + 1), info.id, info.num_elements,
                                variable.values[step].data() + offset),
                     "element variable \"" + variable.name + "\" on block " +
                         std::to_string(info.id) + " at step " + std::to_string(step + 1));
        }
      }
      offset += info.num_elements;
    }
  }
}

std::vector<Variable> named_variables(const std::vector<std::string>& names) {
  std::vector<Variable> variables(names.size());
  for (std::size_t i = 0; i < names.size(); ++i) variables[i].name = names[i];
  return variables;
}

}  // namespace

ExodusData read_exodus(const std::string& path) {
  ExodusFile file(path);
  ExodusData data;
  data.path = path;

  ex_init_params init{};
  file.check(ex_get_init_ext(file.id(), &init), "the header");
  data.title = clean_name(init.title);
  data.dimension = static_cast<int>(init.num_dim);
  if (data.dimension < 0 || data.dimension > 3) {
    throw ExodusError("\"" + path + "\": unsupported dimension " + std::to_string(init.num_dim));
  }

  read_coordinates(file, init.num_nodes, data);
  read_blocks(file, init.num_elem_blk, data);
  data.node_ids = id_map(file, EX_NODE_MAP, init.num_nodes);
  data.element_ids = id_map(file, EX_ELEM_MAP, init.num_elem);
  check_block_sizes(data);

  const int64_t num_steps = ex_inquire_int(file.id(), EX_INQ_TIME);
  if (num_steps < 0) throw ExodusError("\"" + path + "\": cannot read the number of time steps");
  data.times.resize(static_cast<std::size_t>(num_steps));
  if (num_steps > 0) file.check(ex_get_all_times(file.id(), data.times.data()), "time values");

  data.global = named_variables(variable_names(file, EX_GLOBAL, "global"));
  data.nodal = named_variables(variable_names(file, EX_NODAL, "nodal"));
  data.element = named_variables(variable_names(file, EX_ELEM_BLOCK, "element"));
  read_global_values(file, data);
  read_nodal_values(file, init.num_nodes, data);
  read_element_values(file, data);
  return data;
}

}  // namespace kerf::diff
