// Output variables of the Pals material under Peridigm's names: its Lagrange multipliers (one
// variable per multiplier), normalizations and PALS pressure, copied from the material's fields;
// and Stored_Elastic_Energy_Density (J/m^3), computed by the materials that offer it.
#include "io/output_variables.hpp"
#include "materials/pals/pals_fields.hpp"
#include "materials/pals/pals_kernels.hpp"

#include <algorithm>

namespace kerf {

namespace {

using Kind = OutputVariable::Kind;

// Component k of a field with `components` values per point.
OutputVariable component_of(const std::string& name, const std::string& field, int components, int k,
                            const std::string& doc) {
  OutputVariable v;
  v.name = name;
  v.kind = Kind::Element;
  v.doc = doc;
  v.requires_fields = {field};
  v.compute = [field, components, k](const OutputContext& c, double* out) {
    const double* f = c.fields->get(field);
    for (int i = 0; i < c.dec->num_owned; ++i) out[i] = f[static_cast<size_t>(components) * i + k];
  };
  return v;
}

bool register_multipliers() {
  const char* mode[pals::kMultipliers] = {"xx", "yy", "zz", "xy", "xz", "yz"};
  for (int k = 0; k < pals::kMultipliers; ++k) {
    const std::string n = std::to_string(k + 1);
    OutputCatalogue::instance().add(component_of(
        "Lagrange_Multiplier_Dilatation_" + n, pals_field::dilatation_multipliers, pals::kMultipliers, k,
        std::string("PALS dilatation Lagrange multiplier ") + n + " (coefficient of the " + mode[k] +
            " term of the dilatation influence function omega)"));
    OutputCatalogue::instance().add(component_of(
        "Lagrange_Multiplier_Deviatoric_" + n, pals_field::deviatoric_multipliers, pals::kMultipliers, k,
        std::string("PALS deviatoric Lagrange multiplier ") + n + " (" + mode[k] + " mode of the deviatoric influence function sigma)"));
  }
  return true;
}

}  // namespace

KERF_REGISTER_OUTPUT(field_output(pals_field::dilatation_normalization, OutputVariable::Kind::Element, 1, "PALS dilatation influence normalization (1, as Peridigm)"))
KERF_REGISTER_OUTPUT(field_output(pals_field::deviatoric_normalization, OutputVariable::Kind::Element, 1, "PALS deviatoric influence normalization (1, as Peridigm)"))
KERF_REGISTER_OUTPUT(field_output(pals_field::pressure, OutputVariable::Kind::Element, 1, "PALS pressure p = (K + 2G m/9) theta - (2G/3) sum sigma |xi| e V of the force state (Peridigm's Pals_Pressure)"))
KERF_REGISTER_OUTPUT(field_output(pals_field::energy_density, OutputVariable::Kind::Element, 1, "elastic energy density W of the point (J/m^3)", true))

namespace {
const bool kMultipliersRegistered = register_multipliers();
}

}  // namespace kerf
