#include "bc/boundary_condition.hpp"

#include "core/errors.hpp"

namespace kerf {

ComponentSpec point_condition_spec(const std::string& type, const std::string& doc, const std::string& unit) {
  return ComponentSpec(type, doc)
      .required_string("Type", "condition type")
      .optional_string("Node Set", "", "node set: a mesh node set, or a '... Node Set' entry of Boundary Conditions")
      .optional_string("Block", "", "apply to every point of this block instead of a node set")
      .required_string("Coordinate", "component: x, y or z", {"x", "y", "z", "X", "Y", "Z"})
      .required_expression("Value", unit, "value: a number or an expression of x, y, z, t (Peridigm syntax)");
}

CoordinateCondition::CoordinateCondition(const Teuchos::ParameterList& p, const std::string& path)
    : value_(get_string(p, "Value", path), {"x", "y", "z", "t"}, join_path(path, "Value")) {
  const std::string c = get_string(p, "Coordinate", path);
  component_ = (c == "x" || c == "X") ? 0 : (c == "y" || c == "Y") ? 1 : 2;
}

}  // namespace kerf
