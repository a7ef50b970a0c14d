// Peridigm's standard output variables.
#include "io/output_variables.hpp"

#include <algorithm>
#include <cmath>

namespace kerf {

OutputVariable field_output(const std::string& name, OutputVariable::Kind kind, int components, const std::string& doc,
                            bool declared_by_output) {
  OutputVariable v;
  v.name = name;
  v.kind = kind;
  v.components = components;
  v.doc = doc;
  if (declared_by_output) v.declares = {{name, components}};
  else v.requires_fields = {name};
  v.compute = [name, components](const OutputContext& c, double* out) {
    const double* f = c.fields->get(name);
    std::copy(f, f + static_cast<size_t>(components) * c.dec->num_owned, out);
  };
  return v;
}

namespace {

using Kind = OutputVariable::Kind;

OutputVariable force() {
  OutputVariable v;
  v.name = "Force";
  v.kind = Kind::Nodal;
  v.components = 3;
  v.doc = "internal force on the point: Force_Density times Volume (N)";
  v.requires_fields = {field::force_density};
  v.compute = [](const OutputContext& c, double* out) {
    const double* f = c.fields->get(field::force_density);
    const double* vol = c.fields->get(field::volume);
    for (int i = 0; i < c.dec->num_owned; ++i)
      for (int d = 0; d < 3; ++d) out[3 * i + d] = f[3 * i + d] * vol[i];
  };
  return v;
}

// Peridigm writes the internal-force acceleration Force_Density / Density (body forces excluded).
OutputVariable acceleration() {
  OutputVariable v;
  v.name = "Acceleration";
  v.kind = Kind::Nodal;
  v.components = 3;
  v.doc = "acceleration from internal forces, Force_Density / Density, as Peridigm writes it (m/s^2)";
  v.requires_fields = {field::force_density};
  v.compute = [](const OutputContext& c, double* out) {
    const double* f = c.fields->get(field::force_density);
    const double* rho = c.fields->get(field::density);
    for (int i = 0; i < c.dec->num_owned; ++i)
      for (int d = 0; d < 3; ++d) out[3 * i + d] = f[3 * i + d] / rho[i];
  };
  return v;
}

OutputVariable radius() {
  OutputVariable v;
  v.name = "Radius";
  v.doc = "radius of the sphere with the point's volume (m)";
  v.compute = [](const OutputContext& c, double* out) {
    const double* vol = c.fields->get(field::volume);
    for (int i = 0; i < c.dec->num_owned; ++i) out[i] = std::cbrt(3.0 * vol[i] / (4.0 * M_PI));
  };
  return v;
}

OutputVariable element_id() {
  OutputVariable v;
  v.name = "Element_Id";
  v.doc = "the point's global id";
  v.compute = [](const OutputContext& c, double* out) {
    for (int i = 0; i < c.dec->num_owned; ++i) out[i] = static_cast<double>(c.ids[i]);
  };
  return v;
}

OutputVariable proc_num() {
  OutputVariable v;
  v.name = "Proc_Num";
  v.doc = "the rank owning the point";
  v.compute = [](const OutputContext& c, double* out) { std::fill(out, out + c.dec->num_owned, double(c.rank)); };
  return v;
}

OutputVariable number_of_neighbors() {
  OutputVariable v;
  v.name = "Number_Of_Neighbors";
  v.doc = "bonds of the point in the reference configuration";
  v.compute = [](const OutputContext& c, double* out) {
    const auto& off = c.dec->bonds.offsets;
    for (int i = 0; i < c.dec->num_owned; ++i) out[i] = off[i + 1] - off[i];
  };
  return v;
}

OutputVariable damage() {
  OutputVariable v;
  v.name = "Damage";
  v.doc = "fraction of the point's bonds that are broken (sum of bond damage / number of bonds); 0 without a damage model";
  v.compute = [](const OutputContext& c, double* out) {
    const auto& off = c.dec->bonds.offsets;
    if (!c.fields->has_bond_field(field::bond_damage)) {
      std::fill(out, out + c.dec->num_owned, 0.0);
      return;
    }
    const float* d = c.fields->bond(field::bond_damage);
    for (int i = 0; i < c.dec->num_owned; ++i) {
      double sum = 0;
      for (int b = off[i]; b < off[i + 1]; ++b) sum += d[b];
      const int n = off[i + 1] - off[i];
      out[i] = n > 0 ? sum / n : 0.0;
    }
  };
  return v;
}

// rho |v|^2 V / 2 of owned point i: Kinetic_Energy, and summed, Global_Kinetic_Energy.
double kinetic_energy_of(const OutputContext& c, int i) {
  const double* vel = c.fields->get(field::velocity) + 3 * i;
  return 0.5 * c.fields->get(field::density)[i] * c.fields->get(field::volume)[i] *
         (vel[0] * vel[0] + vel[1] * vel[1] + vel[2] * vel[2]);
}

OutputVariable kinetic_energy() {
  OutputVariable v;
  v.name = "Global_Kinetic_Energy";
  v.kind = Kind::Global;
  v.doc = "sum over points of rho |v|^2 V / 2 (J)";
  v.compute = [](const OutputContext& c, double* out) {
    double e = 0;
    for (int i = 0; i < c.dec->num_owned; ++i) e += kinetic_energy_of(c, i);
    *out = e;
  };
  return v;
}

// Peridigm's Kinetic_Energy: the point's own share.
OutputVariable point_kinetic_energy() {
  OutputVariable v;
  v.name = "Kinetic_Energy";
  v.doc = "kinetic energy of the point, rho |v|^2 V / 2 (J)";
  v.compute = [](const OutputContext& c, double* out) {
    for (int i = 0; i < c.dec->num_owned; ++i) out[i] = kinetic_energy_of(c, i);
  };
  return v;
}

OutputVariable strain_energy() {
  OutputVariable v;
  v.name = "Global_Strain_Energy";
  v.kind = Kind::Global;
  v.doc = "sum over points of Stored_Elastic_Energy (J)";
  v.declares = {{"Stored_Elastic_Energy", 1}};
  v.compute = [](const OutputContext& c, double* out) {
    const double* w = c.fields->get("Stored_Elastic_Energy");
    double e = 0;
    for (int i = 0; i < c.dec->num_owned; ++i) e += w[i];
    *out = e;
  };
  return v;
}

// A global the implicit solvers keep in the OutputContext (rank 0 writes it; globals are summed
// over ranks).
template <class Member>
OutputVariable solver_global(const char* name, Member OutputContext::*member, const char* doc) {
  OutputVariable v;
  v.name = name;
  v.kind = Kind::Global;
  v.doc = doc;
  v.compute = [member](const OutputContext& c, double* out) { *out = c.rank == 0 ? static_cast<double>(c.*member) : 0.0; };
  return v;
}

}  // namespace

KERF_REGISTER_OUTPUT(field_output("Displacement", Kind::Nodal, 3, "displacement u (m)"))
KERF_REGISTER_OUTPUT(field_output("Velocity", Kind::Nodal, 3, "velocity (m/s)"))
KERF_REGISTER_OUTPUT(acceleration())
KERF_REGISTER_OUTPUT(field_output("Force_Density", Kind::Nodal, 3, "internal force per unit volume (N/m^3)"))
KERF_REGISTER_OUTPUT(field_output("Contact_Force_Density", Kind::Nodal, 3, "contact force per unit volume (N/m^3)"))
KERF_REGISTER_OUTPUT(force())
KERF_REGISTER_OUTPUT(field_output("Volume", Kind::Element, 1, "point volume (m^3)"))
KERF_REGISTER_OUTPUT(radius())
KERF_REGISTER_OUTPUT(field_output("Horizon", Kind::Element, 1, "point horizon (m)"))
KERF_REGISTER_OUTPUT(field_output("Dilatation", Kind::Element, 1, "dilatation theta (LPS)"))
KERF_REGISTER_OUTPUT(field_output("Weighted_Volume", Kind::Element, 1, "weighted volume m (LPS)"))
KERF_REGISTER_OUTPUT(field_output("Stored_Elastic_Energy", Kind::Element, 1, "elastic energy of the point: density times volume (J)", true))
KERF_REGISTER_OUTPUT(element_id())
KERF_REGISTER_OUTPUT(proc_num())
KERF_REGISTER_OUTPUT(number_of_neighbors())
KERF_REGISTER_OUTPUT(damage())
KERF_REGISTER_OUTPUT(kinetic_energy())
KERF_REGISTER_OUTPUT(point_kinetic_energy())
KERF_REGISTER_OUTPUT(strain_energy())
// Peridigm's counter of nonlinear (Newton) iterations taken so far; 0 under explicit solvers.
KERF_REGISTER_OUTPUT(solver_global("Nonlinear_Solver_Iterations", &OutputContext::nonlinear_solver_iterations,
                                   "Newton iterations taken by the implicit solvers so far (0 for explicit solvers)"))
KERF_REGISTER_OUTPUT(solver_global("Linear_Solver_Iterations", &OutputContext::linear_solver_iterations,
                                   "linear (Krylov) iterations taken by the implicit solvers so far, those of halved "
                                   "attempts included (0 for explicit solvers); consecutive records differ by a load "
                                   "step's count at Output Frequency 1"))
KERF_REGISTER_OUTPUT(solver_global("Residual_Norm", &OutputContext::residual_norm,
                                   "residual of the last converged load step or implicit step: QuasiStatic's |r|_2 + "
                                   "20 |r|_inf and NOXQuasiStatic's |r|_2 of r = V (f + b) (N), Implicit's |r|_2 of "
                                   "Peridigm's r = beta dt^2 (rho a - f - b) (m); 0 before the first"))
KERF_REGISTER_OUTPUT(solver_global("Residual_Tolerance", &OutputContext::residual_tolerance,
                                   "the tolerance that step met, in Residual_Norm's units: the Absolute "
                                   "Tolerance, or the Relative Tolerance times that step's reactions"))

}  // namespace kerf
