// `Elastic Correspondence`: isotropic linear elasticity in rate form (hypoelastic), integrated in
// the unrotated frame, as Peridigm's Elastic Correspondence:
//   d_eps = d dt,  sigma_n+1 = sigma_n + 2 mu dev(d_eps) + K tr(d_eps) I.
#include "materials/correspondence/correspondence_material.hpp"
#include "materials/correspondence/stress_kernels.hpp"

namespace kerf {

namespace {

class ElasticCorrespondence : public CorrespondenceMaterial {
 public:
  static ComponentSpec spec() {
    ComponentSpec s("Elastic Correspondence",
                    "correspondence (non-ordinary state-based) model with hypoelastic isotropic elasticity");
    return add_correspondence_params(s);
  }
  ElasticCorrespondence(const Teuchos::ParameterList& p, const std::string& path) : CorrespondenceMaterial(p, path) {}

 protected:
  void update_stress(const BlockContext& b, double dt, const double* d, const double* stress_n, double* stress_np1) override {
    for (int i = b.begin; i < b.end; ++i)
      correspondence::hypoelastic_update(d + 9 * i, dt, elastic().bulk, elastic().shear, stress_n + 9 * i, stress_np1 + 9 * i);
  }
};

}  // namespace

KERF_REGISTER(Material, "Elastic Correspondence", ElasticCorrespondence)

}  // namespace kerf
