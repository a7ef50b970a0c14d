#pragma once
// The framework every correspondence material shares (Peridigm's CorrespondenceMaterial): shape
// tensor, deformation gradient and its rate, incremental polar decomposition (Flanagan & Taylor),
// the rotation of the stress, the force state T = omega P K^-1 xi and the stabilization of its
// zero-energy modes. A constitutive model is a subclass that only updates the unrotated Cauchy
// stress from the unrotated rate of deformation (update_stress) — one file and one registration
// line, e.g. elastic_correspondence.cpp. Arithmetic in correspondence_kernels.hpp.
#include "materials/elastic_constants.hpp"
#include "materials/material.hpp"

#include <algorithm>
#include <string>
#include <vector>

namespace kerf {

// Field names, as Peridigm writes them (full tensors: 9 values per point, row-major).
namespace correspondence_field {
inline const std::string deformation_gradient = "Deformation_Gradient";
inline const std::string shape_tensor_inverse = "Shape_Tensor_Inverse";
inline const std::string left_stretch = "Left_Stretch_Tensor";  // two-state
inline const std::string rotation = "Rotation_Tensor";          // two-state
inline const std::string rate_of_deformation = "Unrotated_Rate_Of_Deformation";
inline const std::string unrotated_stress = "Unrotated_Cauchy_Stress";  // two-state
inline const std::string cauchy_stress = "Cauchy_Stress";
inline const std::string hourglass_force = "Hourglass_Force_Density";  // 3 per point, on request
inline const std::string von_mises = "Von_Mises_Stress";
inline const std::string eqps = "Equivalent_Plastic_Strain";  // two-state
inline const std::string temperature = "Temperature";  // two-state (Johnson Cook Correspondence)
inline const std::string nonuniform = "Nonuniform_Deformation";  // on request
inline const std::string released = "Correspondence_Released";  // 1 once a point is released (halo)
}  // namespace correspondence_field

// The deck parameters every correspondence model accepts (common + elastic constants +
// stabilization); a model's spec() adds its own after these.
ComponentSpec& add_correspondence_params(ComponentSpec& s);

class CorrespondenceMaterial : public Material {
 public:
  CorrespondenceMaterial(const Teuchos::ParameterList& p, const std::string& path);

  void declare_fields(FieldStore& f) const override;
  std::vector<FieldSpec> optional_outputs() const override {
    return {{correspondence_field::nonuniform, 1}, {correspondence_field::hourglass_force, 3, false, /*sum_ghosts=*/true}};
  }
  void initialize(const BlockContext& b) override;
  void compute_force(const BlockContext& b) override;

  bool rate_form() const override { return true; }
  double density() const override { return density_; }
  double bulk_modulus() const override { return elastic_.bulk; }

 protected:
  // The constitutive model, in the unrotated (corotational) frame: sigma_n+1 from sigma_n and the
  // unrotated rate of deformation d (9 per point) over dt, for the owned points [b.begin, b.end).
  virtual void update_stress(const BlockContext& b, double dt, const double* d, const double* stress_n,
                             double* stress_np1) = 0;
  virtual void declare_model_fields(FieldStore&) const {}
  // The tangent shear modulus of each owned point's current state, for the Wu Ren stabilization,
  // into mu_t[b.begin, b.end): the elastic shear modulus unless the model softens (plasticity:
  // mu H' / (H' + 3 mu)).
  virtual void tangent_shear_moduli(const BlockContext& b, double* mu_t) const {
    std::fill(mu_t + b.begin, mu_t + b.end, elastic_.shear);
  }
  const ElasticConstants& elastic() const { return elastic_; }

 private:
  enum class Stab { None, Hourglass, WuRen, NonuniformElastic };
  double density_;
  ElasticConstants elastic_;
  Stab stabilization_ = Stab::None;
  bool peridigm_rotation_ = false;  // `Rotation Increment` = Peridigm (its formula, for its results)
  double hourglass_coefficient_ = 0.0, stabilization_coefficient_ = 1.0;
  std::string path_;
  // The support of each point's bonds this step (local gradient), or null when not enabled.
  const double* update_support(const BlockContext& b);
  // Whether any local point (owned or ghost) of the block's neighborhoods has been released.
  bool any_released(const BlockContext& b) const;

  std::vector<double> pk1_k_inverse_, stiffness_, support_;  // per local point: P K^-1 (9), G_i, support
  std::vector<double> initial_k_inverse_;  // K^-1 at initialization (9 per point), reused while bonds are intact
  bool local_gradient_ = false;
  double local_radius_ = 1.5;
  std::vector<int> newly_released_;  // this step's newly released owned points
  long long warned_released_ = 0;
};

}  // namespace kerf
