// `Elastic Plastic Correspondence`: J2 perfect plasticity with radial return in the unrotated
// frame, as Peridigm's model of that name (stress_kernels.hpp, j2_update with H = 0).
#include "materials/correspondence/plastic_correspondence.hpp"
#include "materials/correspondence/stress_kernels.hpp"

namespace kerf {

namespace {

class ElasticPlasticCorrespondence : public PlasticCorrespondence {
 public:
  static ComponentSpec spec() {
    ComponentSpec s("Elastic Plastic Correspondence",
                    "correspondence model with hypoelastic elasticity and J2 perfect plasticity (radial return)");
    return add_correspondence_params(s).required_double("Yield Stress", "Pa", "von Mises yield stress", 0.0, true);
  }
  ElasticPlasticCorrespondence(const Teuchos::ParameterList& p, const std::string& path)
      : PlasticCorrespondence(p, path), yield_(get_double(p, "Yield Stress", path)) {}

 protected:
  void hardening_slopes(const BlockContext& b, double* slope) const override {
    std::fill(slope + b.begin, slope + b.end, 0.0);
  }

  void update_stress(const BlockContext& b, double dt, const double* d, const double* stress_n, double* stress_np1) override {
    FieldStore& f = *b.fields;
    const double* eqps_n = f.get_old(correspondence_field::eqps);
    double* eqps = f.get(correspondence_field::eqps);
    double* von_mises = f.get(correspondence_field::von_mises);
    for (int i = b.begin; i < b.end; ++i)
      von_mises[i] = correspondence::j2_update(d + 9 * i, dt, elastic().bulk, elastic().shear, yield_, 0.0, stress_n + 9 * i,
                                               stress_np1 + 9 * i, eqps_n[i], eqps + i);
  }

 private:
  double yield_;
};

}  // namespace

KERF_REGISTER(Material, "Elastic Plastic Correspondence", ElasticPlasticCorrespondence)

}  // namespace kerf
