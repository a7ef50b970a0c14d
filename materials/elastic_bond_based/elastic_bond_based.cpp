// `Elastic Bond Based`: the PMB bond-based material (Poisson's ratio fixed at 1/4), as Peridigm's.
#include "materials/elastic_bond_based/pmb_kernels.hpp"
#include "materials/elastic_bond_based/pmb_tangent.hpp"
#include "materials/material.hpp"
#include "materials/material_common.hpp"

namespace kerf {

namespace {

const std::string kEnergy = "Stored_Elastic_Energy";

class ElasticBondBased : public Material {
 public:
  static ComponentSpec spec() {
    ComponentSpec s("Elastic Bond Based", "bond-based prototype microelastic brittle (PMB) material, c = 18K/(pi delta^4)");
    add_common_material_params(s)
        .required_double("Bulk Modulus", "Pa", "bulk modulus K", 0.0, true)
        .optional_double("Shear Modulus", 0.0, "Pa", "accepted for Peridigm decks; bond-based models fix nu = 1/4");
    return s;
  }
  ElasticBondBased(const Teuchos::ParameterList& p, const std::string& path)
      : density_(get_double(p, "Density", path)), bulk_(get_double(p, "Bulk Modulus", path)) {}

  std::vector<FieldSpec> optional_outputs() const override { return {{kEnergy, 1}}; }

  void compute_force(const BlockContext& b) override {
    FieldStore& f = *b.fields;
    const float* damage = f.has_bond_field(field::bond_damage) ? f.bond(field::bond_damage) : nullptr;
    pmb::force(b.begin, b.end, b.offsets, b.neighbors, f.get(field::coordinates), f.get(field::current_position),
               f.get(field::volume), damage, f.get(field::horizon), bulk_, f.get(field::force_density),
               f.has(kEnergy) ? f.get(kEnergy) : nullptr, b.breaking);
  }
  bool breaks_bonds_by_stretch() const override { return true; }

  bool has_tangent() const override { return true; }
  int tangent_reach() const override { return 1; }
  void add_tangent(const BlockContext& b, TangentSink& sink) override {
    FieldStore& f = *b.fields;
    const float* damage = f.has_bond_field(field::bond_damage) ? f.bond(field::bond_damage) : nullptr;
    pmb::tangent(b.begin, b.end, b.offsets, b.neighbors, f.get(field::coordinates), f.get(field::current_position),
                 f.get(field::volume), damage, f.get(field::horizon), bulk_, sink);
  }

  void apply_tangent(const BlockContext& b, const double* w, double* out) override {
    FieldStore& f = *b.fields;
    const float* damage = f.has_bond_field(field::bond_damage) ? f.bond(field::bond_damage) : nullptr;
    pmb::tangent_apply(b.begin, b.end, b.offsets, b.neighbors, f.get(field::coordinates), f.get(field::current_position),
                       f.get(field::volume), damage, f.get(field::horizon), bulk_, w, out);
  }
  void add_tangent_diagonal(const BlockContext& b, double* diagonal) override {
    FieldStore& f = *b.fields;
    const float* damage = f.has_bond_field(field::bond_damage) ? f.bond(field::bond_damage) : nullptr;
    pmb::tangent_diagonal(b.begin, b.end, b.offsets, b.neighbors, f.get(field::coordinates),
                          f.get(field::current_position), f.get(field::volume), damage, f.get(field::horizon), bulk_,
                          diagonal);
  }

  double density() const override { return density_; }
  double bulk_modulus() const override { return bulk_; }

 private:
  double density_, bulk_;
};

}  // namespace

KERF_REGISTER(Material, "Elastic Bond Based", ElasticBondBased)

}  // namespace kerf
