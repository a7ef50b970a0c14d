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
  // d sigma_y / d eqps of point i's current state.
  virtual double hardening_slope(const FieldStore& f, int i) const = 0;
  // Once yielded, the elastic-plastic tangent of J2 in shear: mu H' / (H' + 3 mu).
  double tangent_shear_modulus(const FieldStore& f, int i) const override {
    const double mu = elastic().shear;
    if (!(f.get(correspondence_field::eqps)[i] > 0.0)) return mu;
    const double h = hardening_slope(f, i);
    return mu * h / (h + 3.0 * mu);
  }
};

}  // namespace kerf
