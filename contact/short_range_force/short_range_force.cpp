// `Short Range Force`: Peridigm's contact model (short_range_force_kernels.hpp).
#include "contact/contact_model.hpp"
#include "contact/short_range_force/short_range_force_kernels.hpp"

namespace kerf {

namespace {

class ShortRangeForce : public ContactModel {
 public:
  static ComponentSpec spec() {
    return ComponentSpec("Short Range Force",
                         "points closer than the contact radius repel like compressed PMB bonds, with Coulomb friction")
        .required_string("Contact Model", "the contact model")
        .required_double("Contact Radius", "m", "distance below which two points repel", 0.0, true)
        .required_double("Spring Constant", "Pa", "stiffness k; the pair constant is 18 k / (pi horizon^4), as Peridigm's",
                         0.0, true)
        .optional_double("Friction Coefficient", 0.0, "", "Coulomb friction coefficient", 0.0)
        .add({"Damping Ratio", ParamType::Double, false, "0", "",
              "fraction of critical damping of a dashpot beside each pair's spring (Kerf's; 0: Peridigm's elastic "
              "contact, 1: critical)",
              0.0, 1.0})
        .optional_string("Friction Model", "Velocity",
                         "Velocity (Peridigm's): mu N against the pair's relative tangential velocity; Stick Slip "
                         "(Kerf's): a tangential spring per pair bounded by mu N, which holds a load below mu N at rest",
                         {"Velocity", "Stick Slip"})
        .optional_bool("Verbose", false, "accepted for Peridigm decks");
  }
  ShortRangeForce(const Teuchos::ParameterList& p, const std::string& path)
      : radius_(get_double(p, "Contact Radius", path)),
        spring_(get_double(p, "Spring Constant", path)),
        friction_(get_double(p, "Friction Coefficient", path)),
        damping_(get_double(p, "Damping Ratio", path)),
        stick_slip_(friction_ > 0.0 && get_string(p, "Friction Model", path) == "Stick Slip") {}

  double contact_radius() const override { return radius_; }
  int pair_state_size() const override { return stick_slip_ ? 3 : 0; }  // Stick Slip: the elastic slip
  void add_force(const ContactPoints& pts, const int* offsets, const int* partners, const double* reach, double dt,
                 double* pair_state, double* f) const override {
    short_range_force::add_force(pts.num_owned, offsets, partners, reach, pts.y, pts.v, pts.volume, pts.horizon,
                                 pts.density, radius_, spring_, friction_, damping_, dt,
                                 stick_slip_ ? pair_state : nullptr, f);
  }

 private:
  double radius_, spring_, friction_, damping_;
  bool stick_slip_;  // Friction Model "Stick Slip" with friction
};

}  // namespace

KERF_REGISTER(ContactModel, "Short Range Force", ShortRangeForce)

}  // namespace kerf
