#include "compare.hpp"

#include <algorithm>
#include <cctype>
#include <optional>
#include <unordered_map>
#include <unordered_set>

namespace kerf::diff {

const char* to_string(Quantity kind) {
  switch (kind) {
    case Quantity::Coordinate:
      return "coordinate";
    case Quantity::Time:
      return "time";
    case Quantity::Global:
      return "global";
    case Quantity::Nodal:
      return "nodal";
    case Quantity::Element:
      return "element";
  }
  return "?";
}

std::size_t ComparisonResult::failing_quantities() const {
  return static_cast<std::size_t>(
      std::count_if(quantities.begin(), quantities.end(),
                    [](const QuantityResult& q) { return q.failures > 0; }));
}

int ComparisonResult::exit_code() const {
  if (!problems.empty()) return exit_status::error;
  return failing_quantities() > 0 ? exit_status::differ : exit_status::match;
}

namespace {

// Which entity of file 2 each entity of file 1 is, by id.
using EntityMatch = std::vector<std::size_t>;

std::string lowercase(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

std::optional<std::size_t> duplicate_index(const std::vector<int64_t>& ids) {
  std::unordered_set<int64_t> seen;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    if (!seen.insert(ids[i]).second) return i;
  }
  return std::nullopt;
}

// Matches by id; nullopt, with the reason among the problems, when the id sets differ.
std::optional<EntityMatch> match_ids(const std::vector<int64_t>& ids1,
                                     const std::vector<int64_t>& ids2, const std::string& what,
                                     ComparisonResult& result) {
  if (ids1.size() != ids2.size()) {
    result.problems.push_back("FILE1 has " + std::to_string(ids1.size()) + " " + what +
                              "s, FILE2 has " + std::to_string(ids2.size()));
    return std::nullopt;
  }
  for (const auto* ids : {&ids1, &ids2}) {
    if (auto at = duplicate_index(*ids)) {
      result.problems.push_back(std::string(ids == &ids1 ? "FILE1" : "FILE2") + " has " + what +
                                " id " + std::to_string((*ids)[*at]) + " twice");
      return std::nullopt;
    }
  }
  std::unordered_map<int64_t, std::size_t> index2;
  for (std::size_t j = 0; j < ids2.size(); ++j) index2.emplace(ids2[j], j);
  EntityMatch match(ids1.size());
  std::size_t unmatched = 0;
  int64_t first_unmatched = 0;
  for (std::size_t i = 0; i < ids1.size(); ++i) {
    const auto found = index2.find(ids1[i]);
    if (found == index2.end()) {
      if (unmatched++ == 0) first_unmatched = ids1[i];
    } else {
      match[i] = found->second;
    }
  }
  if (unmatched > 0) {
    result.problems.push_back(what + " id " + std::to_string(first_unmatched) +
                              " of FILE1 is not in FILE2 (" + std::to_string(unmatched) +
                              " such ids in all)");
    return std::nullopt;
  }
  return match;
}

// Adds one value pair to a quantity's tally.
void tally(QuantityResult& quantity, double value1, double value2, int step, int64_t id) {
  const double delta = quantity.tolerance.delta(value1, value2);
  ++quantity.compared;
  if (delta > quantity.tolerance.value) ++quantity.failures;
  if (delta > quantity.worst_delta) {
    quantity.worst_delta = delta;
    quantity.worst_value1 = value1;
    quantity.worst_value2 = value2;
    quantity.worst_step = step;
    quantity.worst_id = id;
  }
}

QuantityResult start(Quantity kind, std::string name, const Tolerance& tolerance) {
  QuantityResult quantity;
  quantity.kind = kind;
  quantity.name = std::move(name);
  quantity.tolerance = tolerance;
  return quantity;
}

void compare_coordinates(const ExodusData& file1, const ExodusData& file2, const EntityMatch& nodes,
                         const Tolerance& tolerance, ComparisonResult& result) {
  if (file1.dimension != file2.dimension) {
    result.problems.push_back("FILE1 is " + std::to_string(file1.dimension) +
                              "-dimensional, FILE2 " + std::to_string(file2.dimension) +
                              "-dimensional");
    return;
  }
  static const char* const axis_names[] = {"X", "Y", "Z"};
  for (int axis = 0; axis < file1.dimension; ++axis) {
    QuantityResult quantity = start(Quantity::Coordinate, axis_names[axis], tolerance);
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      tally(quantity, file1.coordinates[axis][i], file2.coordinates[axis][nodes[i]], 0,
            file1.node_ids[i]);
    }
    result.quantities.push_back(quantity);
  }
}

void compare_times(const ExodusData& file1, const ExodusData& file2, std::size_t num_steps,
                   const Tolerance& tolerance, ComparisonResult& result) {
  QuantityResult quantity = start(Quantity::Time, "time values", tolerance);
  for (std::size_t step = 0; step < num_steps; ++step) {
    tally(quantity, file1.times[step], file2.times[step], static_cast<int>(step + 1), 0);
  }
  result.quantities.push_back(quantity);
}

// One variable to compare: where it is in each file and how closely.
struct Pairing {
  std::size_t index1 = 0;
  std::size_t index2 = 0;
  Tolerance tolerance;
};

std::optional<std::size_t> find_variable(const std::vector<Variable>& variables,
                                         const std::string& name) {
  const std::string wanted = lowercase(name);  // exodiff matches names case-insensitively
  for (std::size_t i = 0; i < variables.size(); ++i) {
    if (lowercase(variables[i].name) == wanted) return i;
  }
  return std::nullopt;
}

// A listed nodal name that neither file has but whose X/Y/Z components they do ("Displacement"
// for DisplacementX, DisplacementY, DisplacementZ) stands for those components.
std::vector<VariableRule> expand_rule(const VariableRule& rule, Quantity kind,
                                      const std::vector<Variable>& vars1,
                                      const std::vector<Variable>& vars2) {
  const bool present = find_variable(vars1, rule.name) || find_variable(vars2, rule.name);
  if (kind != Quantity::Nodal || present) return {rule};
  std::vector<VariableRule> components;
  for (const char* suffix : {"X", "Y", "Z"}) {
    const std::string name = rule.name + suffix;
    if (find_variable(vars1, name) || find_variable(vars2, name)) {
      components.push_back({name, rule.tolerance});
    }
  }
  return components.empty() ? std::vector<VariableRule>{rule} : components;
}

std::vector<Pairing> pair_variables(const VariableSelection& selection, Quantity kind,
                                    const std::vector<Variable>& vars1,
                                    const std::vector<Variable>& vars2, ComparisonResult& result) {
  const std::string kind_name = to_string(kind);
  std::vector<VariableRule> wanted;
  for (const VariableRule& rule : selection.listed) {
    for (VariableRule& expanded : expand_rule(rule, kind, vars1, vars2)) wanted.push_back(expanded);
  }

  std::vector<Pairing> pairs;
  for (const VariableRule& rule : wanted) {
    const auto index1 = find_variable(vars1, rule.name);
    const auto index2 = find_variable(vars2, rule.name);
    if (index1 && index2) {
      pairs.push_back({*index1, *index2, rule.tolerance});
    } else {
      const char* where = !index1 && !index2 ? "either file" : (!index1 ? "FILE1" : "FILE2");
      result.problems.push_back(kind_name + " variable \"" + rule.name + "\" is not in " + where);
    }
  }
  if (!selection.compare_all) return pairs;

  auto is_excluded = [&](const std::string& name) {
    return std::any_of(
        selection.excluded.begin(), selection.excluded.end(),
        [&](const std::string& excluded) { return lowercase(excluded) == lowercase(name); });
  };
  auto is_wanted = [&](const std::string& name) {
    return std::any_of(wanted.begin(), wanted.end(), [&](const VariableRule& rule) {
      return lowercase(rule.name) == lowercase(name);
    });
  };
  for (std::size_t i = 0; i < vars1.size(); ++i) {
    const std::string& name = vars1[i].name;
    if (is_wanted(name) || is_excluded(name)) continue;
    if (const auto index2 = find_variable(vars2, name)) {
      pairs.push_back({i, *index2, selection.default_tolerance});
    } else {
      result.notes.push_back(kind_name + " variable \"" + name +
                             "\" is only in FILE1; not compared");
    }
  }
  for (const Variable& variable : vars2) {
    if (!find_variable(vars1, variable.name) && !is_excluded(variable.name)) {
      result.notes.push_back(kind_name + " variable \"" + variable.name +
                             "\" is only in FILE2; not compared");
    }
  }
  return pairs;
}

bool defined_at(const Variable& variable, std::size_t entity) {
  return variable.defined.empty() || variable.defined[entity];
}

// Compares one variable at every common step. `match` and `ids` are null for globals (one value).
QuantityResult compare_variable(Quantity kind, const Variable& var1, const Variable& var2,
                                const Tolerance& tolerance, std::size_t num_steps,
                                const EntityMatch* match, const std::vector<int64_t>* ids,
                                ComparisonResult& result) {
  QuantityResult quantity = start(kind, var1.name, tolerance);
  const std::size_t num_entities = match ? match->size() : 1;
  std::size_t defined_in_one_only = 0;
  int64_t first_mismatch_id = 0;
  for (std::size_t i = 0; i < num_entities; ++i) {
    const std::size_t j = match ? (*match)[i] : 0;
    const int64_t id = ids ? (*ids)[i] : 0;
    const bool defined1 = defined_at(var1, i);
    if (defined1 != defined_at(var2, j)) {
      if (defined_in_one_only++ == 0) first_mismatch_id = id;
      continue;
    }
    if (!defined1) continue;
    for (std::size_t step = 0; step < num_steps; ++step) {
      tally(quantity, var1.values[step][i], var2.values[step][j], static_cast<int>(step + 1), id);
    }
  }
  if (defined_in_one_only > 0) {
    result.problems.push_back(std::string(to_string(kind)) + " variable \"" + var1.name +
                              "\" is defined on " + std::to_string(defined_in_one_only) +
                              " elements in one file only (first: id " +
                              std::to_string(first_mismatch_id) + ")");
  }
  return quantity;
}

void compare_kind(Quantity kind, const VariableSelection& selection,
                  const std::vector<Variable>& vars1, const std::vector<Variable>& vars2,
                  std::size_t num_steps, const EntityMatch* match, const std::vector<int64_t>* ids,
                  ComparisonResult& result) {
  for (const Pairing& pair : pair_variables(selection, kind, vars1, vars2, result)) {
    result.quantities.push_back(compare_variable(kind, vars1[pair.index1], vars2[pair.index2],
                                                 pair.tolerance, num_steps, match, ids, result));
  }
}

}  // namespace

ComparisonResult compare(const ExodusData& file1, const ExodusData& file2,
                         const ComparisonSpec& spec) {
  ComparisonResult result;
  const std::optional<EntityMatch> nodes =
      match_ids(file1.node_ids, file2.node_ids, "node", result);
  const std::optional<EntityMatch> elements =
      match_ids(file1.element_ids, file2.element_ids, "element", result);
  // Steps past the shorter file cannot be compared; the count mismatch is itself a problem.
  const std::size_t num_steps = std::min(file1.times.size(), file2.times.size());
  if (file1.times.size() != file2.times.size()) {
    result.problems.push_back("FILE1 has " + std::to_string(file1.times.size()) +
                              " time steps, FILE2 has " + std::to_string(file2.times.size()));
  }

  if (nodes) compare_coordinates(file1, file2, *nodes, spec.coordinates, result);
  compare_times(file1, file2, num_steps, spec.time_steps, result);
  compare_kind(Quantity::Global, spec.global, file1.global, file2.global, num_steps, nullptr,
               nullptr, result);
  // Without matched entities the variables of that kind are still paired, so a missing variable
  // is reported, but no values are compared.
  static const EntityMatch no_entities;
  static const std::vector<int64_t> no_ids;
  compare_kind(Quantity::Nodal, spec.nodal, file1.nodal, file2.nodal, num_steps,
               nodes ? &*nodes : &no_entities, nodes ? &file1.node_ids : &no_ids, result);
  compare_kind(Quantity::Element, spec.element, file1.element, file2.element, num_steps,
               elements ? &*elements : &no_entities, elements ? &file1.element_ids : &no_ids,
               result);
  return result;
}

}  // namespace kerf::diff
