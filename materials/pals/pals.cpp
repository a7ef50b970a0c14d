// `Pals`: the position-aware linear solid (Mitchell, Silling & Littlewood 2015), as Peridigm's Pals
// material, and consistent under bond damage: when a point's bonds break its Lagrange multipliers
// and weighted volume are recomputed from the surviving bonds, where those give admissible
// influence functions (pals_kernels.hpp, reference_state_point). Arithmetic in pals_kernels.hpp.
#include "core/errors.hpp"
#include "core/influence_function.hpp"
#include "materials/elastic_constants.hpp"
#include "materials/material.hpp"
#include "materials/material_common.hpp"
#include "materials/pals/pals_fields.hpp"
#include "materials/pals/pals_kernels.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace kerf {

namespace {

const std::vector<std::string> kInfluenceChoices = {"One", "Parabolic Decay", "Gaussian"};

class Pals : public Material {
 public:
  static ComponentSpec spec() {
    ComponentSpec s("Pals",
                    "position-aware linear solid (PALS): LPS with per-point dilatation and deviatoric influence functions "
                    "whose Lagrange multipliers make surface points reproduce the local moduli");
    add_common_material_params(s);
    add_elastic_constant_params(s)
        .optional_string("Dilatation Influence Function", "One",
                         "trial influence function omega0(|xi|, horizon) of the dilatation (Peridigm's names); the "
                         "Discretization's Influence Function is not used by Pals",
                         kInfluenceChoices)
        .optional_string("Deviatoric Influence Function", "One",
                         "trial influence function sigma0(|xi|, horizon) of the deviatoric extension", kInfluenceChoices)
        .optional_string("Damaged Multipliers", "Recompute",
                         "Recompute (Kerf): a point whose bonds broke gets its Lagrange multipliers recomputed from "
                         "its surviving bonds while they stay admissible, so it keeps the local moduli; Keep "
                         "(Peridigm's Pals): the intact multipliers are kept and broken bonds lose their share",
                         {"Recompute", "Keep"})
        .optional_double("Hourglass Coefficient", 0.0, "",
                         "accepted for Peridigm decks, no effect: a correspondence-model parameter that Peridigm's Pals "
                         "ignores too (its InterfaceAwareDamageModel decks give it)");
    return s;
  }

  Pals(const Teuchos::ParameterList& p, const std::string& path)
      : recompute_(get_string(p, "Damaged Multipliers", path) == "Recompute"),
        density_(get_double(p, "Density", path)),
        c_(read_elastic_constants(p, path)),
        omega0_(get_string(p, "Dilatation Influence Function", path), join_path(path, "Dilatation Influence Function")),
        sigma0_(get_string(p, "Deviatoric Influence Function", path), join_path(path, "Deviatoric Influence Function")) {}

  void declare_fields(FieldStore& f) const override {
    f.declare({pals_field::weighted_volume, 1});
    f.declare({pals_field::dilatation, 1});
    f.declare({pals_field::pressure, 1});
    f.declare({pals_field::dilatation_multipliers, pals::kMultipliers});
    f.declare({pals_field::deviatoric_multipliers, pals::kMultipliers});
    f.declare({pals_field::dilatation_normalization, 1});
    f.declare({pals_field::deviatoric_normalization, 1});
    if (recompute_) f.declare({pals_field::damage_sum, 1});  // Keep never recomputes: no sum to track
  }
  std::vector<FieldSpec> optional_outputs() const override {
    return {{pals_field::energy, 1}, {pals_field::energy_density, 1}};
  }

  void initialize(const BlockContext& b) override {
    FieldStore& f = *b.fields;
    int largest = 0;
    for (int i = b.begin; i < b.end; ++i) largest = std::max(largest, b.offsets[i + 1] - b.offsets[i]);
    scratch_.assign(8 * static_cast<size_t>(largest) + 8, 0.0);
    // Over the rank's whole neighbor list (a material may serve several blocks); NaN keys: every
    // point's bonds are formed at their first force evaluation, from the multipliers then in the
    // field store (those of a restored checkpoint included).
    cache_bonds_.assign(pals::kCachedPerBond * static_cast<size_t>(b.offsets[b.num_owned]), 0.0);
    cache_key_.assign(pals::kCacheKey * static_cast<size_t>(b.num_owned), std::nan(""));
    with_influence([&](const auto& w0, const auto& s0) {
      pals::reference_state(b.begin, b.end, b.offsets, b.neighbors, f.get(field::coordinates), f.get(field::volume),
                            damage(f), f.get(field::horizon), w0, s0, state(f));
    });
  }

  void compute_force(const BlockContext& b) override {
    FieldStore& f = *b.fields;
    double* energy = f.has(pals_field::energy) ? f.get(pals_field::energy) : nullptr;
    double* density = f.has(pals_field::energy_density) ? f.get(pals_field::energy_density) : nullptr;
    with_influence([&](const auto& w0, const auto& s0) {
      pals::dilatation_and_force(b.begin, b.end, b.offsets, b.neighbors, f.get(field::coordinates),
                                 f.get(field::current_position), f.get(field::volume), damage(f), f.get(field::horizon),
                                 c_.bulk, c_.shear, w0, s0, state(f), pals::BondCache{cache_bonds_.data(), cache_key_.data()},
                                 f.get(pals_field::dilatation),
                                 f.get(pals_field::pressure), f.get(field::force_density), density, energy,
                                 scratch_.data(), nullptr, b.breaking);
    });
  }
  bool breaks_bonds_by_stretch() const override { return true; }
  double bond_bytes() const override { return sizeof(double) * static_cast<double>(cache_bonds_.size()); }

  double density() const override { return density_; }
  double bulk_modulus() const override { return c_.bulk; }

 private:
  static const float* damage(FieldStore& f) {
    return f.has_bond_field(field::bond_damage) ? f.bond(field::bond_damage) : nullptr;
  }
  // With Damaged Multipliers: Keep no damage sum is tracked (nor declared), so no point is ever
  // recomputed.
  pals::ReferenceState state(FieldStore& f) const {
    pals::ReferenceState s;
    s.lambda = f.get(pals_field::dilatation_multipliers);
    s.tau = f.get(pals_field::deviatoric_multipliers);
    s.omega_norm = f.get(pals_field::dilatation_normalization);
    s.sigma_norm = f.get(pals_field::deviatoric_normalization);
    s.m = f.get(pals_field::weighted_volume);
    s.damage_sum = recompute_ ? f.get(pals_field::damage_sum) : nullptr;
    return s;
  }
  // Calls g(omega0, sigma0) with the trial influence functions resolved once per call ("One"
  // costs nothing inside the bond loops).
  template <class G>
  void with_influence(G&& g) const {
    if (omega0_.kind() == InfluenceFunction::Kind::One && sigma0_.kind() == InfluenceFunction::Kind::One) {
      const auto one = [](double, double) { return 1.0; };
      g(one, one);
    } else {
      g(omega0_, sigma0_);
    }
  }

  bool recompute_;
  double density_;
  ElasticConstants c_;
  InfluenceFunction omega0_, sigma0_;
  std::vector<double> scratch_;  // per-bond records of one neighborhood (see pals_kernels.hpp)
  // The bonds' reference quantities of the force loop and what they were formed from
  // (pals::BondCache): 32 bytes per bond.
  std::vector<double> cache_bonds_, cache_key_;
};

}  // namespace

KERF_REGISTER(Material, "Pals", Pals)

}  // namespace kerf
