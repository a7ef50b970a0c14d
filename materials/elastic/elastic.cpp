// `Elastic`: the linear peridynamic solid (LPS), ordinary state-based, as Peridigm's Elastic
// material. Arithmetic in lps_kernels.hpp.
#include "core/errors.hpp"
#include "materials/elastic/lps_kernels.hpp"
#include "materials/elastic/lps_tangent.hpp"
#include "materials/elastic_constants.hpp"
#include "materials/material.hpp"
#include "materials/material_common.hpp"

#include <algorithm>
#include <vector>

namespace kerf {

namespace {

const std::string kWeightedVolume = "Weighted_Volume";
const std::string kDilatation = "Dilatation";
const std::string kEnergy = "Stored_Elastic_Energy";

class Elastic : public Material {
 public:
  static ComponentSpec spec() {
    ComponentSpec s("Elastic", "linear peridynamic solid (LPS): ordinary state-based, dilatation + deviatoric parts");
    add_common_material_params(s);
    add_elastic_constant_params(s)
        .optional_bool("Apply Shear Correction Factor", false, "Peridigm's surface shear correction (not supported when true)")
        .optional_double("Thermal Expansion Coefficient", 0.0, "1/K", "thermal expansion (not supported when non-zero)");
    return s;
  }

  Elastic(const Teuchos::ParameterList& p, const std::string& path)
      : density_(get_double(p, "Density", path)), c_(read_elastic_constants(p, path)) {
    if (get_bool(p, "Apply Shear Correction Factor", path))
      throw NotSupported(join_path(path, "Apply Shear Correction Factor"), "true");
    if (get_double(p, "Thermal Expansion Coefficient", path) != 0.0)
      throw NotSupported(join_path(path, "Thermal Expansion Coefficient"),
                         std::to_string(get_double(p, "Thermal Expansion Coefficient", path)));
  }

  void declare_fields(FieldStore& f) const override {
    f.declare({kWeightedVolume, 1});
    f.declare({kDilatation, 1});
  }
  std::vector<FieldSpec> optional_outputs() const override { return {{kEnergy, 1}}; }

  void initialize(const BlockContext& b) override {
    FieldStore& f = *b.fields;
    int largest = 0;
    for (int i = b.begin; i < b.end; ++i) largest = std::max(largest, b.offsets[i + 1] - b.offsets[i]);
    // One material may serve several blocks: keep room for the largest neighborhood of any.
    scratch_.resize(std::max(scratch_.size(), 6 * static_cast<size_t>(largest)), 0.0);
    with_influence_function(b, [&](const auto& omega) {
      lps::weighted_volume(b.begin, b.end, b.offsets, b.neighbors, f.get(field::coordinates), f.get(field::volume),
                           f.get(field::horizon), omega, f.get(kWeightedVolume));
    });
  }

  void compute_force(const BlockContext& b) override {
    FieldStore& f = *b.fields;
    const float* damage = f.has_bond_field(field::bond_damage) ? f.bond(field::bond_damage) : nullptr;
    double* energy = f.has(kEnergy) ? f.get(kEnergy) : nullptr;
    with_influence_function(b, [&](const auto& omega) {
      lps::dilatation_and_force(b.begin, b.end, b.offsets, b.neighbors, f.get(field::coordinates),
                                f.get(field::current_position), f.get(field::volume), damage, f.get(kWeightedVolume),
                                f.get(field::horizon), c_.bulk, c_.shear, omega, f.get(kDilatation),
                                f.get(field::force_density), energy, scratch_.data(), b.breaking);
    });
  }
  bool breaks_bonds_by_stretch() const override { return true; }
  double bond_bytes() const override { return sizeof(double) * static_cast<double>(linearized_.size()); }

  bool has_tangent() const override { return true; }
  void add_tangent(const BlockContext& b, TangentSink& sink) override {
    FieldStore& f = *b.fields;
    int largest = 0;
    for (int i = b.begin; i < b.end; ++i) largest = std::max(largest, b.offsets[i + 1] - b.offsets[i]);
    tangent_scratch_.resize(lps::tangent_scratch_size(largest));
    tangent_cols_.resize(largest + 1);
    const float* damage = f.has_bond_field(field::bond_damage) ? f.bond(field::bond_damage) : nullptr;
    with_influence_function(b, [&](const auto& omega) {
      lps::tangent(b.begin, b.end, b.offsets, b.neighbors, f.get(field::coordinates), f.get(field::current_position),
                   f.get(field::volume), damage, f.get(kWeightedVolume), f.get(field::horizon), c_.bulk, c_.shear, omega,
                   tangent_scratch_.data(), tangent_cols_.data(), sink);
    });
  }

  void linearize(const BlockContext& b) override {
    FieldStore& f = *b.fields;
    const float* damage = f.has_bond_field(field::bond_damage) ? f.bond(field::bond_damage) : nullptr;
    reserve_tangent_scratch(b);
    // Indexed by bond: the blocks this material serves share it.
    linearized_.resize(lps::kLinearized * static_cast<size_t>(b.offsets[b.num_owned]));
    with_influence_function(b, [&](const auto& omega) {
      lps::tangent_linearize(b.begin, b.end, b.offsets, b.neighbors, f.get(field::coordinates),
                             f.get(field::current_position), f.get(field::volume), damage, f.get(kWeightedVolume),
                             f.get(field::horizon), c_.bulk, c_.shear, omega, linearized_.data(), tangent_scratch_.data());
    });
  }
  void apply_tangent(const BlockContext& b, const double* w, double* out) override {
    reserve_tangent_scratch(b);
    lps::tangent_apply_linearized(b.begin, b.end, b.offsets, b.neighbors, b.fields->get(field::volume), linearized_.data(),
                                  w, out, tangent_scratch_.data());
  }
  void add_tangent_diagonal(const BlockContext& b, double* diagonal) override {
    FieldStore& f = *b.fields;
    const float* damage = f.has_bond_field(field::bond_damage) ? f.bond(field::bond_damage) : nullptr;
    reserve_tangent_scratch(b);
    with_influence_function(b, [&](const auto& omega) {
      lps::tangent_diagonal(b.begin, b.end, b.offsets, b.neighbors, f.get(field::coordinates),
                            f.get(field::current_position), f.get(field::volume), damage, f.get(kWeightedVolume),
                            f.get(field::horizon), c_.bulk, c_.shear, omega, diagonal, tangent_scratch_.data());
    });
  }

  double density() const override { return density_; }
  double bulk_modulus() const override { return c_.bulk; }

 private:
  // 12 doubles per bond of the block's largest neighborhood (lps::tangent_apply, tangent_diagonal).
  void reserve_tangent_scratch(const BlockContext& b) {
    int largest = 0;
    for (int i = b.begin; i < b.end; ++i) largest = std::max(largest, b.offsets[i + 1] - b.offsets[i]);
    if (tangent_scratch_.size() < 12 * static_cast<size_t>(largest)) tangent_scratch_.resize(12 * static_cast<size_t>(largest));
  }

  double density_;
  ElasticConstants c_;
  std::vector<double> scratch_;  // per-bond geometry of one neighborhood (see lps_kernels.hpp)
  std::vector<double> tangent_scratch_;  // one neighborhood's dense tangent rows (lps_tangent.hpp)
  std::vector<int> tangent_cols_;
  std::vector<double> linearized_;  // the frozen tangent, lps::kLinearized per bond (lps::tangent_linearize)
};

}  // namespace

KERF_REGISTER(Material, "Elastic", Elastic)

}  // namespace kerf
