#include "materials/correspondence/correspondence_material.hpp"

#include "core/errors.hpp"
#include "core/mat3.hpp"
#include "materials/correspondence/correspondence_kernels.hpp"
#include "materials/material_common.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace kerf {

namespace cf = correspondence_field;

namespace {
// A point whose rate of deformation over one step, |d| dt, exceeds this is released, as one with
// det F <= 0 is: a strain increment of order one in a single step (normal steps take 1e-4) means
// its F no longer describes its neighborhood (a neighborhood losing bonds makes F jump). In the
// fine cutting run at K_IC 65 one rake-face point's own force went from 3e14 to 2.5e18 N/m^3 in
// two steps and blew the run up; released, it is a free particle (input_decks/orthogonal_cutting).
// A quasi-static load step is exempt: its increment is the user's, and one that is too large is
// halved by the solver instead (with a point released in it, the halved step "converged" on
// forces that were simply gone: verification/AdaptiveQuasiStaticSolver).
constexpr double kMaximumStrainIncrement = 0.5;
const char* kAutomatic = "Automatic";
const char* kNone = "None";
const char* kHourglass = "Littlewood Hourglass";
const char* kWuRen = "Wu Ren";
const char* kNonuniformElastic = "Nonuniform Elastic";
const char* kRodrigues = "Rodrigues";
const char* kPeridigmRotation = "Peridigm";
}  // namespace

ComponentSpec& add_correspondence_params(ComponentSpec& s) {
  add_common_material_params(s);
  add_elastic_constant_params(s);
  ParamSpec hg{"Hourglass Coefficient", ParamType::Double, false, "", "",
               "Littlewood's hourglass stiffness as a fraction of the PMB micromodulus 18K/(pi delta^4) (Peridigm's "
               "parameter; typical 0.02). Giving it selects 'Littlewood Hourglass' unless 'Stabilization Type' says "
               "otherwise",
               0.0};
  s.add(hg);
  s.optional_string("Stabilization Type", kAutomatic,
                    "how zero-energy modes are resisted: 'Wu Ren' (a force state on the non-uniform deformation z = Y - "
                    "F xi whose stiffness follows the material's current tangent), 'Nonuniform Elastic' (the same with "
                    "the elastic stiffness), 'Littlewood Hourglass' (Peridigm's), 'None'. 'Automatic': Littlewood "
                    "Hourglass when the deck gives 'Hourglass Coefficient' (as Peridigm), else Wu Ren",
                    {kAutomatic, kWuRen, kNonuniformElastic, kHourglass, kNone});
  s.optional_bool("Local Gradient", false,
                  "Wu & Ren's mixed local/nonlocal gradient: points with a prescribed displacement, and points a "
                  "rigid tool or contact pushed in the last step, compute F (and carry force) from their bonds "
                  "shorter than 'Local Gradient Radius' only, so kinematic constraints act at the points");
  s.optional_double("Local Gradient Radius", 1.5, "spacings",
                    "support of the local gradient, in units of the point's spacing cbrt(V) (1.5: the 18 face and "
                    "edge neighbors of a cubic lattice)",
                    1.0);
  s.optional_string("Rotation Increment", kRodrigues,
                    "how the rotation R of F = V R is advanced from the spin over a step: 'Rodrigues' (exp(dt Omega): R "
                    "stays a rotation), 'Peridigm' (Peridigm's formula, whose second-order term has the opposite sign, "
                    "so R drifts from a rotation by (dt |omega|)^2 per step under spin: for reproducing Peridigm's "
                    "results, e.g. its AdaptiveQuasiStaticSolver gold)",
                    {kRodrigues, kPeridigmRotation});
  s.optional_double("Stabilization Coefficient", 1.0, "",
                    "scale of the 'Wu Ren' and 'Nonuniform Elastic' stiffness G = c (K + 4/3 mu) (mu_t / mu) "
                    "tr(K^-1)/3 (mu_t = mu for Nonuniform Elastic); 1 makes a non-uniform mode as stiff as a uniform "
                    "strain of the same size",
                    0.0);
  return s;
}

CorrespondenceMaterial::CorrespondenceMaterial(const Teuchos::ParameterList& p, const std::string& path)
    : density_(get_double(p, "Density", path)), elastic_(read_elastic_constants(p, path)), path_(path) {
  const bool has_coefficient = p.isParameter("Hourglass Coefficient");
  if (has_coefficient) hourglass_coefficient_ = get_double(p, "Hourglass Coefficient", path);
  stabilization_coefficient_ = get_double(p, "Stabilization Coefficient", path);
  const std::string type = get_string(p, "Stabilization Type", path);
  if (type == kAutomatic) stabilization_ = has_coefficient ? Stab::Hourglass : Stab::WuRen;
  else if (type == kHourglass) stabilization_ = Stab::Hourglass;
  else if (type == kWuRen) stabilization_ = Stab::WuRen;
  else if (type == kNonuniformElastic) stabilization_ = Stab::NonuniformElastic;
  else stabilization_ = Stab::None;
  if (stabilization_ == Stab::Hourglass && !has_coefficient)
    throw DeckError(join_path(path, "Hourglass Coefficient"),
                    "missing: 'Stabilization Type' is 'Littlewood Hourglass', which needs its coefficient (typical 0.02)");
  if (stabilization_ == Stab::Hourglass && hourglass_coefficient_ == 0.0) stabilization_ = Stab::None;
  local_gradient_ = get_bool(p, "Local Gradient", path);
  local_radius_ = get_double(p, "Local Gradient Radius", path);
  peridigm_rotation_ = get_string(p, "Rotation Increment", path) == kPeridigmRotation;
}

bool CorrespondenceMaterial::any_released(const BlockContext& b) const {
  const double* released = b.fields->get(correspondence_field::released);
  for (int i = 0; i < b.num_local; ++i)
    if (released[i] > 0.0) return true;
  return false;
}

// Which points use the local gradient this step (support = local radius) and which the full
// horizon (support = infinity): the points whose displacement is prescribed and the points contact
// or a rigid tool pushed in the last step. Making a whole horizon-wide layer local
// was tried and is worse (docs/correspondence.md, "Local gradient").
const double* CorrespondenceMaterial::update_support(const BlockContext& b) {
  if (!local_gradient_) return nullptr;
  FieldStore& f = *b.fields;
  const double* constrained = f.get(field::essential_boundary);
  const double* contact = f.has("Contact_Force_Density") ? f.get("Contact_Force_Density") : nullptr;
  const double* volume = f.get(field::volume);
  for (int i = b.begin; i < b.end; ++i) {
    const bool touched = contact && (contact[3 * i] != 0.0 || contact[3 * i + 1] != 0.0 || contact[3 * i + 2] != 0.0);
    support_[i] = constrained[i] > 0.0 || touched ? local_radius_ * std::cbrt(volume[i]) * (1.0 + 1e-9) : INFINITY;
  }
  return support_.data();
}

void CorrespondenceMaterial::declare_fields(FieldStore& f) const {
  f.declare({field::velocity, 3, /*halo=*/true});
  f.declare({cf::deformation_gradient, 9});
  f.declare({cf::shape_tensor_inverse, 9});
  f.declare({cf::left_stretch, 9, false, false, /*two_state=*/true});
  f.declare({cf::rotation, 9, false, false, true});
  f.declare({cf::rate_of_deformation, 9});
  f.declare({cf::unrotated_stress, 9, false, false, true});
  f.declare({cf::cauchy_stress, 9});
  if (local_gradient_) f.declare({field::essential_boundary, 1});
  f.declare({cf::released, 1, /*halo=*/true, false, false, /*history=*/true});
  declare_model_fields(f);
}

void CorrespondenceMaterial::initialize(const BlockContext& b) {
  FieldStore& f = *b.fields;
  // V = R = I at both states (Peridigm's initialization); the stress starts at zero.
  for (const std::string* name : {&cf::left_stretch, &cf::rotation})
    for (double* t : {f.get(*name), f.get_old(*name)})
      for (int i = b.begin; i < b.end; ++i) mat3::identity(t + 9 * i);
  const size_t n = static_cast<size_t>(b.num_local);
  pk1_k_inverse_.resize(std::max(pk1_k_inverse_.size(), 9 * n), 0.0);
  stiffness_.resize(std::max(stiffness_.size(), n), 0.0);
  support_.resize(std::max(support_.size(), n), INFINITY);
  const float* damage = f.has_bond_field(field::bond_damage) ? f.bond(field::bond_damage) : nullptr;
  with_influence_function(b, [&](const auto& omega) {
    correspondence::kinematics(b.begin, b.end, b.offsets, b.neighbors, f.get(field::coordinates),
                               f.get(field::current_position), nullptr, f.get(field::volume), f.get(field::horizon),
                               damage, omega, f.get(cf::shape_tensor_inverse), f.get(cf::deformation_gradient), nullptr);
  });
  initial_k_inverse_.resize(std::max(initial_k_inverse_.size(), 9 * n), 0.0);
  const double* k_inverse = f.get(cf::shape_tensor_inverse);
  std::copy(k_inverse + 9 * static_cast<size_t>(b.begin), k_inverse + 9 * static_cast<size_t>(b.end),
            initial_k_inverse_.begin() + 9 * static_cast<size_t>(b.begin));
}

void CorrespondenceMaterial::compute_force(const BlockContext& b) {
  FieldStore& f = *b.fields;
  const float* damage = f.has_bond_field(field::bond_damage) ? f.bond(field::bond_damage) : nullptr;
  double* k_inverse = f.get(cf::shape_tensor_inverse);
  double* F = f.get(cf::deformation_gradient);
  // Fdot shares the rotated-stress array, which is only filled after the rotation update.
  double* F_dot = f.get(cf::cauchy_stress);
  double* released = f.get(cf::released);
  correspondence::BondMask mask;
  mask.support = update_support(b);
  mask.released = any_released(b) ? released : nullptr;
  // Without bond damage, local gradient or released neighbors the shape tensor keeps its
  // initial value.
  const double* known = damage || mask.support || mask.released ? nullptr : initial_k_inverse_.data();
  with_influence_function(b, [&](const auto& omega) {
    correspondence::kinematics(b.begin, b.end, b.offsets, b.neighbors, f.get(field::coordinates),
                               f.get(field::current_position), f.get(field::velocity), f.get(field::volume),
                               f.get(field::horizon), damage, omega, k_inverse, F, F_dot, mask, known);
  });
  for (int i = b.begin; i < b.end; ++i)  // once released, always: a free particle
    if (released[i] > 0.0) std::fill(k_inverse + 9 * static_cast<size_t>(i), k_inverse + 9 * static_cast<size_t>(i) + 9, 0.0);

  const double dt = b.dt;
  const double* V_n = f.get_old(cf::left_stretch);
  const double* R_n = f.get_old(cf::rotation);
  double* V = f.get(cf::left_stretch);
  double* R = f.get(cf::rotation);
  double* d = f.get(cf::rate_of_deformation);
  const auto increment =
      peridigm_rotation_ ? correspondence::RotationIncrement::Peridigm : correspondence::RotationIncrement::Rodrigues;
  for (int i = b.begin; i < b.end; ++i) {
    const size_t o = 9 * static_cast<size_t>(i);
    const bool singular_k = correspondence::is_released(k_inverse + o);
    const bool singular_f =
        !singular_k && !correspondence::rotation_update(F + o, F_dot + o, V_n + o, R_n + o, dt, V + o, R + o, d + o, increment);
    if (singular_k || singular_f ||
        (!b.load_step && dt * std::sqrt(mat3::contract(d + o, d + o)) > kMaximumStrainIncrement)) {
      std::copy(V_n + o, V_n + o + 9, V + o);
      std::copy(R_n + o, R_n + o + 9, R + o);
      std::fill(d + o, d + o + 9, 0.0);
      // Released, unless a load step made F singular: that point is counted as inverted below.
      if (!(singular_f && b.load_step)) std::fill(k_inverse + o, k_inverse + o + 9, 0.0);
    }
  }

  const double* stress_n = f.get_old(cf::unrotated_stress);
  double* stress = f.get(cf::unrotated_stress);
  update_stress(b, dt, d, stress_n, stress);

  // sigma = R sigma_unrotated R^T; P = J sigma F^-T; the force state needs P K^-1.
  double* cauchy = f.get(cf::cauchy_stress);
  long long released_count = 0;
  newly_released_.clear();
  const double mu = elastic_.shear, K = elastic_.bulk;
  const double* degradation = f.has(field::stress_degradation) ? f.get(field::stress_degradation) : nullptr;
  // The tangent shear modulus of each point's current state (mu while elastic, less once it
  // yields), for the Wu Ren stiffness: a function of the state, not of this step's increment, so
  // it only decreases as plastic strain grows and the stabilization can dissipate but never pump
  // energy in (a stiffness that toggled between elastic and plastic values from step to step
  // would). Held in stiffness_ until the stiffness itself replaces it below.
  if (stabilization_ == Stab::WuRen) tangent_shear_moduli(b, stiffness_.data());
  for (int i = b.begin; i < b.end; ++i) {
    const size_t o = 9 * static_cast<size_t>(i);
    double tmp[9], F_inv[9] = {0}, P[9];
    mat3::mul_bt(stress + o, R + o, tmp);
    mat3::mul(R + o, tmp, cauchy + o);
    double* A = pk1_k_inverse_.data() + o;
    const double J = correspondence::is_released(k_inverse + o) ? 0.0 : mat3::invert(F + o, F_inv);
    if (!(J > 0.0) || !std::isfinite(J)) {  // singular shape tensor, or an inverted point
      std::fill(A, A + 9, 0.0);
      if (b.load_step && !correspondence::is_released(k_inverse + o)) {
        // A load step that inverts a point is too large, not a reason to release it: the state
        // is inadmissible and the solver retries the step smaller.
        ++*b.inverted_points;
        continue;
      }
      std::fill(k_inverse + o, k_inverse + o + 9, 0.0);
      newly_released_.push_back(i);  // flagged after this step's force loop (every rank alike)
      ++released_count;
      continue;
    }
    // A damage model's stress degradation (1 - D, continuum damage) scales what the point carries.
    const double intact = degradation ? degradation[i] : 1.0;
    mat3::mul_bt(cauchy + o, F_inv, tmp);
    for (int k = 0; k < 9; ++k) P[k] = intact * J * tmp[k];
    mat3::mul(P, k_inverse + o, A);
    if (stabilization_ == Stab::WuRen || stabilization_ == Stab::NonuniformElastic) {
      // The whole stiffness follows mu_t / mu: a yielding metal's flow (isochoric, non-uniform on
      // the horizon's scale) is not resisted by its elastic bulk modulus.
      const double mu_t = stabilization_ == Stab::WuRen ? stiffness_[i] : mu;
      stiffness_[i] = intact * stabilization_coefficient_ * (K + 4.0 / 3.0 * mu) * (mu_t / mu) * mat3::trace(k_inverse + o) / 3.0;
    }
  }
  if (released_count > 2 * warned_released_) {  // first time, then each doubling: a few lines, not one per step
    std::fprintf(stderr,
                 "warning: %s: %lld points carry no correspondence force (too few surviving bonds for an invertible "
                 "shape tensor, det F <= 0, or a strain increment over 0.5 in one explicit time step)\n",
                 path_.c_str(), released_count);
    warned_released_ = released_count;
  }

  correspondence::Stabilization stab;
  if (stabilization_ == Stab::Hourglass) {
    stab.kind = correspondence::Stabilization::Kind::Hourglass;
    stab.hourglass_constant = hourglass_coefficient_ * 18.0 * K / M_PI;
  } else if (stabilization_ == Stab::WuRen || stabilization_ == Stab::NonuniformElastic) {
    stab.kind = correspondence::Stabilization::Kind::NonUniform;
    stab.stiffness = stiffness_.data();
  }
  with_influence_function(b, [&](const auto& omega) {
    correspondence::add_force(b.begin, b.end, b.offsets, b.neighbors, f.get(field::coordinates),
                              f.get(field::current_position), f.get(field::volume), f.get(field::horizon), damage, omega,
                              pk1_k_inverse_.data(), k_inverse, F, stab, f.get(field::force_density),
                              f.has(cf::hourglass_force) ? f.get(cf::hourglass_force) : nullptr, mask);
    if (f.has(cf::nonuniform))
      correspondence::nonuniform_measure(b.begin, b.end, b.offsets, b.neighbors, f.get(field::coordinates),
                                         f.get(field::current_position), f.get(field::volume), f.get(field::horizon),
                                         damage, omega, F, f.get(cf::nonuniform), mask);
  });
  // Neighbors leave the released points out from the next evaluation on (the flag reaches ghosts
  // with the halo import at its start).
  for (int i : newly_released_) released[i] = 1.0;
}

}  // namespace kerf
