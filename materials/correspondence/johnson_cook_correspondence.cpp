// `Johnson Cook Correspondence`: J2 plasticity with the Johnson-Cook flow stress (strain
// hardening, strain-rate hardening, thermal softening) and adiabatic heating through a
// Taylor-Quinney coefficient, for metal cutting and impact (Wu & Ren 2015 use it for machining).
// Stress update: stress_kernels.hpp, johnson_cook_update; temperature:
//   T_n+1 = T_n + beta sigma_y d_eqps / (rho c_p).
#include "io/output_variables.hpp"
#include "materials/correspondence/plastic_correspondence.hpp"
#include "materials/correspondence/stress_kernels.hpp"

#include <algorithm>
#include <cmath>

namespace kerf {

namespace {

const std::string& kTemperature = correspondence_field::temperature;

class JohnsonCookCorrespondence : public PlasticCorrespondence {
 public:
  static ComponentSpec spec() {
    ComponentSpec s("Johnson Cook Correspondence",
                    "correspondence model with hypoelastic elasticity, J2 plasticity with the Johnson-Cook flow stress "
                    "(A + B eqps^n)(1 + C ln(rate/rate0))(1 - T*^m) and adiabatic heating");
    return add_correspondence_params(s)
        .required_double("Yield Stress", "Pa", "A: the initial yield stress", 0.0, true)
        .required_double("Hardening Constant", "Pa", "B", 0.0)
        .required_double("Hardening Exponent", "", "n", 0.0, true)
        .optional_double("Strain Rate Constant", 0.0, "", "C", 0.0)
        .optional_double("Reference Strain Rate", 1.0, "1/s", "rate0: rates below it add no strength", 0.0, true)
        .optional_double("Thermal Softening Exponent", 1.0, "", "m", 0.0, true)
        .required_double("Reference Temperature", "K", "T0 of T* = (T - T0)/(Tm - T0) (any unit, used consistently)")
        .required_double("Melting Temperature", "K", "Tm")
        .required_double("Specific Heat", "J/(kg K)", "c_p of the adiabatic heating", 0.0, true)
        .optional_double("Taylor Quinney Coefficient", 0.9, "",
                         "beta: fraction of the plastic work turned into heat (0 for isothermal)", 0.0)
        .add({"Initial Temperature", ParamType::Double, false, "", "K",
              "temperature at the start (default: the reference temperature)"});
  }
  JohnsonCookCorrespondence(const Teuchos::ParameterList& p, const std::string& path) : PlasticCorrespondence(p, path) {
    jc_.A = get_double(p, "Yield Stress", path);
    jc_.B = get_double(p, "Hardening Constant", path);
    jc_.n = get_double(p, "Hardening Exponent", path);
    jc_.C = get_double(p, "Strain Rate Constant", path);
    jc_.reference_rate = get_double(p, "Reference Strain Rate", path);
    jc_.m = get_double(p, "Thermal Softening Exponent", path);
    jc_.T0 = get_double(p, "Reference Temperature", path);
    jc_.Tm = get_double(p, "Melting Temperature", path);
    if (!(jc_.Tm > jc_.T0))
      throw DeckError(join_path(path, "Melting Temperature"), "value " + format_number(jc_.Tm) +
                                                                  " must exceed the Reference Temperature " + format_number(jc_.T0));
    initial_temperature_ = p.isParameter("Initial Temperature") ? get_double(p, "Initial Temperature", path) : jc_.T0;
    specific_heat_ = get_double(p, "Specific Heat", path);
    taylor_quinney_ = get_double(p, "Taylor Quinney Coefficient", path);
    if (taylor_quinney_ > 1.0)
      throw DeckError(join_path(path, "Taylor Quinney Coefficient"),
                      "value " + format_number(taylor_quinney_) + " is a fraction of the plastic work: expected 0 to 1");
  }

  void initialize(const BlockContext& b) override {
    PlasticCorrespondence::initialize(b);
    for (double* T : {b.fields->get(kTemperature), b.fields->get_old(kTemperature)})
      std::fill(T + b.begin, T + b.end, initial_temperature_);
  }

 protected:
  void declare_model_fields(FieldStore& f) const override {
    PlasticCorrespondence::declare_model_fields(f);
    f.declare({kTemperature, 1, false, false, /*two_state=*/true});
  }

  // Strain hardening at the current temperature (the rate factor taken as 1).
  void hardening_slopes(const BlockContext& b, double* slope) const override {
    const double* eqps = b.fields->get(correspondence_field::eqps);
    const double* T = b.fields->get(kTemperature);
    for (int i = b.begin; i < b.end; ++i)  // (only read where eqps > 0)
      slope[i] = eqps[i] > 0.0 ? jc_.B * jc_.n * std::pow(eqps[i], jc_.n - 1.0) * jc_.thermal(T[i]) : 0.0;
  }

  void update_stress(const BlockContext& b, double dt, const double* d, const double* stress_n, double* stress_np1) override {
    FieldStore& f = *b.fields;
    const double* eqps_n = f.get_old(correspondence_field::eqps);
    double* eqps = f.get(correspondence_field::eqps);
    double* von_mises = f.get(correspondence_field::von_mises);
    const double* T_n = f.get_old(kTemperature);
    double* T = f.get(kTemperature);
    const double heating = taylor_quinney_ / (density() * specific_heat_);
    for (int i = b.begin; i < b.end; ++i) {
      double dg = 0.0;
      von_mises[i] = correspondence::johnson_cook_update(d + 9 * i, dt, elastic().bulk, elastic().shear, jc_, T_n[i],
                                                         stress_n + 9 * i, stress_np1 + 9 * i, eqps_n[i], eqps + i, &dg);
      // A molten point has no strength left, so no plastic work heats it further.
      T[i] = std::min(T_n[i] + heating * von_mises[i] * dg, jc_.Tm);
    }
  }

 private:
  correspondence::JohnsonCook jc_;
  double initial_temperature_ = 0, specific_heat_ = 1, taylor_quinney_ = 0.9;
};

}  // namespace

KERF_REGISTER(Material, "Johnson Cook Correspondence", JohnsonCookCorrespondence)

// Temperature is written by the models that carry it (Johnson Cook Correspondence).
KERF_REGISTER_OUTPUT(field_output(kTemperature, OutputVariable::Kind::Element, 1,
                                  "temperature of the point (adiabatic heating by plastic work), in the deck's temperature unit"))

}  // namespace kerf
