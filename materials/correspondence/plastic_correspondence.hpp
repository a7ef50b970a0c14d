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
};

}  // namespace kerf
