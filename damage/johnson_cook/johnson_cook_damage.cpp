// `Johnson Cook`: ductile damage accumulated per point from the equivalent plastic strain of a
// plastic correspondence material (Johnson Cook Correspondence, Elastic Plastic or Isotropic
// Hardening Correspondence). Two laws:
//  - without `Fracture Energy`: D = sum d_eqps / eps_f(triaxiality, rate, temperature) (Johnson &
//    Cook 1985), the point failing when D reaches the Critical Damage;
//  - with `Fracture Energy` G_f: that sum only initiates damage; D then grows with the equivalent
//    plastic displacement L d_eqps over u_f = 2 G_f / sigma_0 (johnson_cook_damage_kernels.hpp,
//    evolve_damage), so a failing band dissipates G_f per unit area whatever the spacing.
// A point at the Melting Temperature fails (`Fail At Melting`, the default): the Johnson-Cook flow
// stress is zero there, so the point would carry pressure only, with nothing to resist its
// zero-energy modes (the Wu Ren stiffness follows the tangent, zero too).
// With Stress Degradation (the default) the point's stress is scaled by 1 - D / Critical Damage
// on the way (continuum damage: it softens gradually instead of failing at full strength). A
// point whose D reaches the Critical Damage fails: all its bonds break, so it is released
// (carries no force), and every neighbor's shape tensor and deformation gradient are rebuilt
// from the bonds that survive (the seed's neighbor-particle reconstruction; the correspondence
// kinematics weight bonds by 1 - bond damage). A neighbor left without an invertible shape
// tensor is released too.
//
// Order within a step, chosen so that any rank count gives the same answer: first the bonds of
// points that failed by the previous step break (their D, ghosts included, was imported at the
// start of this evaluation), then the owned points' D grows by the plastic strain of the last
// step. A failure therefore takes effect one step after D reaches the threshold.
#include "core/errors.hpp"
#include "damage/damage_model.hpp"
#include "damage/johnson_cook/johnson_cook_damage_kernels.hpp"
#include "io/output_variables.hpp"
#include "materials/correspondence/correspondence_material.hpp"

#include <algorithm>

namespace kerf {

namespace {

const std::string kDuctileDamage = "Ductile_Damage";  // D per point (halo: neighbors read it)
const std::string kEqpsSeen = "Ductile_Damage_Eqps";  // eqps already counted into D
// With a Fracture Energy: the Johnson-Cook initiation criterion sum d_eqps / eps_f (output), and
// the von Mises stress at initiation (0 before), which sets the softening slope.
const std::string kInitiation = "Damage_Initiation";
const std::string kInitiationStress = "Damage_Initiation_Stress";
const std::string& kEqps = correspondence_field::eqps;
const std::string& kCauchy = correspondence_field::cauchy_stress;
const std::string& kTemperature = correspondence_field::temperature;

class JohnsonCookDamage : public DamageModel {
 public:
  static ComponentSpec spec() {
    return ComponentSpec("Johnson Cook",
                         "ductile damage per point, D = sum d_eqps / eps_f with the Johnson-Cook failure strain "
                         "[D1 + D2 exp(D3 triaxiality)][1 + D4 ln(rate/rate0)][1 + D5 T*]; needs a plastic "
                         "correspondence material")
        .required_string("Damage Model", "the damage model")
        .required_double("D1", "", "failure strain constant D1")
        .required_double("D2", "", "failure strain constant D2")
        .required_double("D3", "", "triaxiality exponent D3")
        .optional_double("D4", 0.0, "", "strain-rate constant D4")
        .optional_double("D5", 0.0, "", "temperature constant D5")
        .optional_double("Reference Strain Rate", 1.0, "1/s", "rate0", 0.0, true)
        .optional_double("Reference Temperature", 0.0, "K", "T0 of T* (with D5; the material's Temperature is used)")
        .optional_double("Melting Temperature", 1.0, "K", "Tm of T*")
        .optional_double("Critical Damage", 1.0, "", "D at which a point fails", 0.0, true)
        .optional_bool("Stress Degradation", true,
                       "continuum damage: a damaged point's stress is scaled by 1 - D/Critical Damage, so it softens "
                       "on its way to failure (false: full strength until it fails)")
        .optional_bool("Fail At Melting", true,
                       "a point that reaches the Melting Temperature (when the deck gives one) fails: its "
                       "Johnson-Cook flow stress is zero there, so it carries no shear and nothing resists its "
                       "zero-energy modes")
        .optional_double("Fracture Energy", 0.0, "J/m^2",
                         "G_f of a fracture-energy damage evolution: the Johnson-Cook criterion then only initiates "
                         "damage, and D grows as L d_eqps sigma_0 / (2 G_f) (linear softening over the plastic "
                         "displacement, Hillerborg); 0: none, D is the Johnson-Cook sum itself",
                         0.0, false)
        .optional_double("Characteristic Length", 0.0, "m",
                         "L of the fracture-energy evolution, the width a failing band is given; 0: the cube root of "
                         "each point's volume (its spacing)",
                         0.0, false);
  }
  JohnsonCookDamage(const Teuchos::ParameterList& p, const std::string& path) {
    p_.D1 = get_double(p, "D1", path), p_.D2 = get_double(p, "D2", path), p_.D3 = get_double(p, "D3", path);
    p_.D4 = get_double(p, "D4", path), p_.D5 = get_double(p, "D5", path);
    p_.reference_rate = get_double(p, "Reference Strain Rate", path);
    p_.T0 = get_double(p, "Reference Temperature", path), p_.Tm = get_double(p, "Melting Temperature", path);
    if (p_.D5 != 0.0 && !(p_.Tm > p_.T0))
      throw DeckError(join_path(path, "Melting Temperature"),
                      "value " + format_number(p_.Tm) + " must exceed the Reference Temperature " + format_number(p_.T0));
    critical_ = get_double(p, "Critical Damage", path);
    degradation_ = get_bool(p, "Stress Degradation", path);
    // (only against a melting temperature the deck gives: the default 1 K only closes T*)
    fail_at_melting_ = get_bool(p, "Fail At Melting", path) && p.isParameter("Melting Temperature");
    fracture_energy_ = get_double(p, "Fracture Energy", path);
    length_ = get_double(p, "Characteristic Length", path);
    if (length_ > 0.0 && fracture_energy_ == 0.0)
      throw DeckError(join_path(path, "Characteristic Length"),
                      "value " + format_number(length_) + " is used only with a Fracture Energy; give one (J/m^2)");
    path_ = path;
  }

  void declare_fields(FieldStore& f) const override {
    f.declare_bond_field(field::bond_damage);
    constexpr bool history = true;  // accumulated in place: a retried load step restores them
    f.declare({kDuctileDamage, 1, /*halo=*/true, false, false, history});
    f.declare({kEqpsSeen, 1, false, false, false, history});
    if (degradation_) f.declare({field::stress_degradation, 1, false, false, false, history});
    if (fracture_energy_ > 0.0)
      f.declare({kInitiation, 1, false, false, false, history}), f.declare({kInitiationStress, 1, false, false, false, history});
  }

  long long update_bond_damage(const BlockContext& b) override {
    FieldStore& f = *b.fields;
    if (!f.has(kEqps) || !f.has(kCauchy))
      throw RunError(path_ + ": the Johnson Cook damage model needs a plastic correspondence material (one with "
                             "Equivalent_Plastic_Strain), e.g. 'Johnson Cook Correspondence', on its blocks");
    double* D = f.get(kDuctileDamage);
    float* bond_damage = f.bond(field::bond_damage);
    long long broken = 0;
    for (int i = b.begin; i < b.end; ++i)
      for (int k = b.offsets[i]; k < b.offsets[i + 1]; ++k)
        if (bond_damage[k] < 1.0f && (D[i] >= critical_ || D[b.neighbors[k]] >= critical_)) bond_damage[k] = 1.0f, ++broken;
    const double* eqps = f.get(kEqps);
    const double* sigma = f.get(kCauchy);
    const double* T = f.has(kTemperature) ? f.get(kTemperature) : nullptr;
    double* seen = f.get(kEqpsSeen);
    const bool evolution = fracture_energy_ > 0.0;
    double* initiation = evolution ? f.get(kInitiation) : nullptr;
    double* initiation_stress = evolution ? f.get(kInitiationStress) : nullptr;
    const double* volume = f.get(field::volume);
    for (int i = b.begin; i < b.end; ++i) {
      const double increment = eqps[i] - seen[i];
      if (!(increment > 0.0)) continue;
      const double rate = b.dt > 0.0 ? increment / b.dt : 0.0;
      const double* sigma_i = sigma + 9 * static_cast<size_t>(i);
      const double q = johnson_cook_damage::von_mises(sigma_i);
      const double eps_f = johnson_cook_damage::failure_strain(p_, johnson_cook_damage::triaxiality(sigma_i, q), rate,
                                                               T ? T[i] : p_.T0);
      const double next =
          evolution ? johnson_cook_damage::evolve_damage(increment, eps_f, q,
                                                         length_ > 0.0 ? length_ : std::cbrt(volume[i]),
                                                         fracture_energy_, initiation[i], initiation_stress[i], D[i])
                    : D[i] + increment / eps_f;
      D[i] = std::min(next, critical_);
      seen[i] = eqps[i];
    }
    if (fail_at_melting_ && T)
      for (int i = b.begin; i < b.end; ++i)
        if (T[i] >= p_.Tm) D[i] = critical_;
    if (degradation_) {
      double* degradation = f.get(field::stress_degradation);
      for (int i = b.begin; i < b.end; ++i) degradation[i] = 1.0 - D[i] / critical_;
    }
    return broken;
  }

 private:
  johnson_cook_damage::Parameters p_;
  double critical_ = 1.0;
  bool degradation_ = true;
  bool fail_at_melting_ = true;
  double fracture_energy_ = 0.0;  // J/m^2; 0: no damage evolution
  double length_ = 0.0;           // m; 0: the cube root of each point's volume
  std::string path_;
};

}  // namespace

KERF_REGISTER(DamageModel, "Johnson Cook", JohnsonCookDamage)

KERF_REGISTER_OUTPUT(field_output(kDuctileDamage, OutputVariable::Kind::Element, 1,
                                  "Johnson-Cook ductile damage D of the point (1: failed, its bonds broken)"))
KERF_REGISTER_OUTPUT(field_output(kInitiation, OutputVariable::Kind::Element, 1,
                                  "Johnson-Cook damage initiation criterion sum d_eqps / eps_f (with a Fracture Energy; "
                                  "damage grows once it reaches 1)"))

}  // namespace kerf
