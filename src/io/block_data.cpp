#include "io/block_data.hpp"

#include "core/errors.hpp"

#include <algorithm>
#include <cmath>

namespace kerf {

ComponentSpec block_data_spec() {
  return ComponentSpec("Block_Data", "a global output variable: the sum, minimum or maximum of a point variable over a block")
      .required_string("Compute Class", "the compute class", {"Block_Data"})
      .required_string("Calculation Type", "how the block's values combine", {"Sum", "Minimum", "Maximum"})
      .required_string("Block", "a mesh block name")
      .required_string("Variable", "a point output variable (scalar or vector), e.g. Stored_Elastic_Energy or Force")
      .required_string("Output Label", "the name of the global variable written");
}

std::vector<DeckOutputVariable> read_compute_classes(Teuchos::ParameterList& list, const std::string& path) {
  std::vector<DeckOutputVariable> out;
  for (auto it = list.begin(); it != list.end(); ++it) {
    const std::string name = list.name(it), p = join_path(path, name);
    if (!list.isSublist(name)) throw DeckError(p, "expected a compute class list");
    Teuchos::ParameterList& l = list.sublist(name);
    if (l.isParameter("Compute Class") && get_string(l, "Compute Class", p) != "Block_Data")
      throw NotSupported(join_path(p, "Compute Class"), get_string(l, "Compute Class", p), "Kerf has Block_Data");
    block_data_spec().check(l, p);
    const std::string var_name = get_string(l, "Variable", p), type = get_string(l, "Calculation Type", p);
    const OutputVariable* base = OutputCatalogue::instance().find(var_name);
    if (!base)
      throw DeckError(join_path(p, "Variable"), "unknown output variable '" + var_name + "'" +
                                                    did_you_mean_hint(var_name, OutputCatalogue::instance().names()));
    if (base->kind == OutputVariable::Kind::Global)
      throw DeckError(join_path(p, "Variable"), "'" + var_name + "' is a global variable, not a point variable");
    DeckOutputVariable d;
    d.block_name = get_string(l, "Block", p);
    d.block_path = join_path(p, "Block");
    d.block = std::make_shared<int>(-1);
    OutputVariable& v = d.variable;
    v.name = get_string(l, "Output Label", p);
    v.kind = OutputVariable::Kind::Global;
    v.components = base->components;  // a vector's sum is a vector (Output LabelX, Y, Z)
    v.doc = type + " of " + var_name + " over " + d.block_name;
    v.declares = base->declares;
    v.requires_fields = base->requires_fields;
    v.reduce = type == "Sum" ? OutputVariable::Reduce::Sum
               : type == "Minimum" ? OutputVariable::Reduce::Min
                                   : OutputVariable::Reduce::Max;
    const auto point_values = base->compute;
    const auto reduce = v.reduce;
    const std::shared_ptr<int> block = d.block;
    const int nc = base->components;
    v.compute = [point_values, reduce, block, nc](const OutputContext& c, double* out) {
      std::vector<double> values(static_cast<size_t>(c.dec->num_owned) * nc);
      point_values(c, values.data());
      const int first = c.dec->block_begin[*block], last = c.dec->block_begin[*block + 1];
      for (int k = 0; k < nc; ++k) {
        double r = reduce == OutputVariable::Reduce::Sum ? 0.0 : reduce == OutputVariable::Reduce::Min ? INFINITY : -INFINITY;
        for (int i = first; i < last; ++i) {
          const double x = values[static_cast<size_t>(i) * nc + k];
          r = reduce == OutputVariable::Reduce::Sum ? r + x : reduce == OutputVariable::Reduce::Min ? std::min(r, x) : std::max(r, x);
        }
        out[k] = r;
      }
    };
    out.push_back(std::move(d));
  }
  return out;
}

}  // namespace kerf
