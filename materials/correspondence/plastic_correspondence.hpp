#pragma once
// The J2-plastic correspondence models' shared state: equivalent plastic strain (two-state) and
// von Mises stress, declared on top of the correspondence framework's fields.
#include "materials/correspondence/correspondence_material.hpp"

namespace kerf {

class PlasticCorrespondence : public CorrespondenceMaterial {
 public:
  using CorrespondenceMaterial::CorrespondenceMaterial;

 protected:
  void declare_model_fields(FieldStore& f) const override {
    f.declare({correspondence_field::eqps, 1, false, false, /*two_state=*/true});
    f.declare({correspondence_field::von_mises, 1});
  }
  // d sigma_y / d eqps of each owned point's current state, into slope[b.begin, b.end).
  virtual void hardening_slopes(const BlockContext& b, double* slope) const = 0;
  // Once yielded, the elastic-plastic tangent of J2 in shear: mu H' / (H' + 3 mu).
  void tangent_shear_moduli(const BlockContext& b, double* mu_t) const override {
    const double mu = elastic().shear;
    const double* eqps = b.fields->get(correspondence_field::eqps);
    hardening_slopes(b, mu_t);
    for (int i = b.begin; i < b.end; ++i) mu_t[i] = eqps[i] > 0.0 ? mu * mu_t[i] / (mu_t[i] + 3.0 * mu) : mu;
  }
};

}  // namespace kerf
