// `Isotropic Hardening Correspondence`: J2 plasticity with linear isotropic hardening,
// sigma_y(eqps) = Y + H eqps, as Peridigm's model of that name, including its optional flaw: a
// Gaussian dip of the yield stress, Y (1 - m exp(-|x - x_f|^2 / s^2)), that seeds localization.
#include "materials/correspondence/plastic_correspondence.hpp"
#include "materials/correspondence/stress_kernels.hpp"

#include <cmath>

namespace kerf {

namespace {

class IsotropicHardeningCorrespondence : public PlasticCorrespondence {
 public:
  static ComponentSpec spec() {
    ComponentSpec s("Isotropic Hardening Correspondence",
                    "correspondence model with hypoelastic elasticity and J2 plasticity with linear isotropic hardening");
    return add_correspondence_params(s)
        .required_double("Yield Stress", "Pa", "initial von Mises yield stress Y", 0.0, true)
        .required_double("Hardening Modulus", "Pa", "H in sigma_y = Y + H eqps", 0.0)
        .optional_bool("Enable Flaw", false, "lower the yield stress around a point (Peridigm's flaw)")
        .optional_double("Flaw Location X", 0.0, "m", "flaw centre")
        .optional_double("Flaw Location Y", 0.0, "m", "flaw centre")
        .optional_double("Flaw Location Z", 0.0, "m", "flaw centre")
        .optional_double("Flaw Size", 1.0, "m", "flaw radius s of the Gaussian dip", 0.0, true)
        .optional_double("Flaw Magnitude", 0.0, "", "depth m of the dip (0 to 1)", 0.0);
  }
  IsotropicHardeningCorrespondence(const Teuchos::ParameterList& p, const std::string& path)
      : PlasticCorrespondence(p, path),
        yield_(get_double(p, "Yield Stress", path)),
        hardening_(get_double(p, "Hardening Modulus", path)),
        flaw_(get_bool(p, "Enable Flaw", path)),
        flaw_at_{get_double(p, "Flaw Location X", path), get_double(p, "Flaw Location Y", path),
                 get_double(p, "Flaw Location Z", path)},
        flaw_size_(get_double(p, "Flaw Size", path)),
        flaw_magnitude_(get_double(p, "Flaw Magnitude", path)) {
    if (flaw_magnitude_ > 1.0)
      throw DeckError(join_path(path, "Flaw Magnitude"), "value " + format_number(flaw_magnitude_) +
                                                             " would make the yield stress negative: expected 0 to 1");
  }

 protected:
  void hardening_slopes(const BlockContext& b, double* slope) const override {
    std::fill(slope + b.begin, slope + b.end, hardening_);
  }

  void update_stress(const BlockContext& b, double dt, const double* d, const double* stress_n, double* stress_np1) override {
    FieldStore& f = *b.fields;
    const double* x = f.get(field::coordinates);
    const double* eqps_n = f.get_old(correspondence_field::eqps);
    double* eqps = f.get(correspondence_field::eqps);
    double* von_mises = f.get(correspondence_field::von_mises);
    for (int i = b.begin; i < b.end; ++i) {
      double yield = yield_;
      if (flaw_) {
        double r2 = 0.0;
        for (int k = 0; k < 3; ++k) r2 += (x[3 * i + k] - flaw_at_[k]) * (x[3 * i + k] - flaw_at_[k]);
        yield *= 1.0 - flaw_magnitude_ * std::exp(-r2 / (flaw_size_ * flaw_size_));
      }
      von_mises[i] = correspondence::j2_update(d + 9 * i, dt, elastic().bulk, elastic().shear, yield, hardening_,
                                               stress_n + 9 * i, stress_np1 + 9 * i, eqps_n[i], eqps + i);
    }
  }

 private:
  double yield_, hardening_;
  bool flaw_;
  double flaw_at_[3];
  double flaw_size_, flaw_magnitude_;
};

}  // namespace

KERF_REGISTER(Material, "Isotropic Hardening Correspondence", IsotropicHardeningCorrespondence)

}  // namespace kerf
