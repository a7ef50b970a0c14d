// Output variables of the correspondence materials under Peridigm's names: full tensors (written
// NameXX ... NameZZ), the stabilization force density and the plasticity state.
#include "io/output_variables.hpp"
#include "materials/correspondence/correspondence_material.hpp"

namespace kerf {

namespace {

using Kind = OutputVariable::Kind;
namespace cf = correspondence_field;

}  // namespace

KERF_REGISTER_OUTPUT(field_output(cf::deformation_gradient, Kind::Element, 9, "correspondence deformation gradient F = (sum omega Y (x) xi V) K^-1"))
KERF_REGISTER_OUTPUT(field_output(cf::shape_tensor_inverse, Kind::Element, 9, "inverse of the correspondence shape tensor K = sum omega xi (x) xi V (1/m^5)"))
KERF_REGISTER_OUTPUT(field_output(cf::left_stretch, Kind::Element, 9, "left stretch tensor V of F = V R (Flanagan-Taylor incremental polar decomposition)"))
KERF_REGISTER_OUTPUT(field_output(cf::rotation, Kind::Element, 9, "rotation tensor R of F = V R"))
KERF_REGISTER_OUTPUT(field_output(cf::rate_of_deformation, Kind::Element, 9, "unrotated rate of deformation R^T D R (1/s)"))
KERF_REGISTER_OUTPUT(field_output(cf::cauchy_stress, Kind::Element, 9, "Cauchy stress (Pa)"))
KERF_REGISTER_OUTPUT(field_output(cf::unrotated_stress, Kind::Element, 9, "unrotated (corotational) Cauchy stress R^T sigma R (Pa)"))
KERF_REGISTER_OUTPUT([] {  // accumulated by the correspondence materials only when requested, ghosts included
  OutputVariable v = field_output(cf::hourglass_force, Kind::Nodal, 3,
                                  "force density of the correspondence stabilization (hourglass or Wu Ren), included in Force (N/m^3)",
                                  true);
  v.declares[0].sum_ghosts = true;
  return v;
}())
KERF_REGISTER_OUTPUT(field_output(cf::released, Kind::Element, 1, "1 where a correspondence point is released (no invertible shape tensor, det F <= 0, or a strain increment over 0.5 in one explicit time step): a free particle from then on, else 0"))
KERF_REGISTER_OUTPUT(field_output(cf::von_mises, Kind::Element, 1, "von Mises stress of the plastic correspondence models (Pa)"))
KERF_REGISTER_OUTPUT(field_output(cf::eqps, Kind::Element, 1, "equivalent plastic strain"))
KERF_REGISTER_OUTPUT(field_output(cf::nonuniform, Kind::Element, 1, "size of the non-uniform deformation around the point, sum omega |Y - F xi|^2 V / sum omega |xi|^2 V (a squared strain; zero for affine deformations, grown by zero-energy modes)", true))

}  // namespace kerf
