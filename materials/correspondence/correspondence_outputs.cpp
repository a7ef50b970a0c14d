// Output variables of the correspondence materials under Peridigm's names: full tensors (written
// NameXX ... NameZZ), the stabilization force density and the plasticity state.
#include "io/output_variables.hpp"
#include "materials/correspondence/correspondence_material.hpp"

#include <algorithm>

namespace kerf {

namespace {

OutputVariable copy_of(const std::string& name, OutputVariable::Kind kind, int components, const std::string& doc) {
  OutputVariable v;
  v.name = name;
  v.kind = kind;
  v.components = components;
  v.doc = doc;
  v.requires_fields = {name};
  v.compute = [name, components](const OutputContext& c, double* out) {
    const double* f = c.fields->get(name);
    std::copy(f, f + static_cast<size_t>(components) * c.dec->num_owned, out);
  };
  return v;
}

// Computed by the correspondence materials only when an output asks for it.
OutputVariable declared(const std::string& name, const std::string& doc) {
  OutputVariable v = copy_of(name, OutputVariable::Kind::Element, 1, doc);
  v.requires_fields.clear();
  v.declares = {{name, 1}};
  return v;
}

using Kind = OutputVariable::Kind;
namespace cf = correspondence_field;

}  // namespace

KERF_REGISTER_OUTPUT(copy_of(cf::deformation_gradient, Kind::Element, 9, "correspondence deformation gradient F = (sum omega Y (x) xi V) K^-1"))
KERF_REGISTER_OUTPUT(copy_of(cf::shape_tensor_inverse, Kind::Element, 9, "inverse of the correspondence shape tensor K = sum omega xi (x) xi V (1/m^5)"))
KERF_REGISTER_OUTPUT(copy_of(cf::left_stretch, Kind::Element, 9, "left stretch tensor V of F = V R (Flanagan-Taylor incremental polar decomposition)"))
KERF_REGISTER_OUTPUT(copy_of(cf::rotation, Kind::Element, 9, "rotation tensor R of F = V R"))
KERF_REGISTER_OUTPUT(copy_of(cf::rate_of_deformation, Kind::Element, 9, "unrotated rate of deformation R^T D R (1/s)"))
KERF_REGISTER_OUTPUT(copy_of(cf::cauchy_stress, Kind::Element, 9, "Cauchy stress (Pa)"))
KERF_REGISTER_OUTPUT(copy_of(cf::unrotated_stress, Kind::Element, 9, "unrotated (corotational) Cauchy stress R^T sigma R (Pa)"))
KERF_REGISTER_OUTPUT([] {
  OutputVariable v = copy_of(cf::hourglass_force, Kind::Nodal, 3,
                             "force density of the correspondence stabilization (hourglass or Wu Ren), included in Force (N/m^3)");
  v.requires_fields.clear();  // accumulated by the correspondence materials only when requested
  v.declares = {{cf::hourglass_force, 3, false, /*sum_ghosts=*/true}};
  return v;
}())
KERF_REGISTER_OUTPUT(copy_of(cf::von_mises, Kind::Element, 1, "von Mises stress of the plastic correspondence models (Pa)"))
KERF_REGISTER_OUTPUT(copy_of(cf::eqps, Kind::Element, 1, "equivalent plastic strain"))
KERF_REGISTER_OUTPUT(declared(cf::nonuniform, "size of the non-uniform deformation around the point, sum omega |Y - F xi|^2 V / sum omega |xi|^2 V (a squared strain; zero for affine deformations, grown by zero-energy modes)"))

}  // namespace kerf
