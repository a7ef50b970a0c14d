// `Critical Stretch`: bonds break when stretched past `Critical Stretch` (Peridigm's model;
// the test is core/stretch_breaking.hpp's).
#include "core/errors.hpp"
#include "damage/damage_model.hpp"

namespace kerf {

namespace {

class CriticalStretch : public DamageModel {
 public:
  static ComponentSpec spec() {
    return ComponentSpec("Critical Stretch", "a bond breaks once its stretch exceeds the critical stretch")
        .required_string("Damage Model", "the damage model")
        .required_double("Critical Stretch", "", "stretch at which a bond breaks", 0.0, true)
        .optional_double("Thermal Expansion Coefficient", 0.0, "1/K", "thermal expansion (not supported when non-zero)")
        .optional_bool("Verbose", false, "accepted for Peridigm decks");
  }
  CriticalStretch(const Teuchos::ParameterList& p, const std::string& path)
      : limits_(StretchLimits::tension(get_double(p, "Critical Stretch", path))) {
    if (get_double(p, "Thermal Expansion Coefficient", path) != 0.0)
      throw NotSupported(join_path(path, "Thermal Expansion Coefficient"),
                         std::to_string(get_double(p, "Thermal Expansion Coefficient", path)));
  }

  void declare_fields(FieldStore& f) const override { f.declare_bond_field(field::bond_damage); }

  long long update_bond_damage(const BlockContext& b) override {
    FieldStore& f = *b.fields;
    return break_bonds(b.begin, b.end, b.offsets, b.neighbors, f.get(field::coordinates), f.get(field::current_position),
                       limits_, f.bond(field::bond_damage));
  }
  const StretchLimits* stretch_limits() const override { return &limits_; }

 private:
  StretchLimits limits_;
};

}  // namespace

KERF_REGISTER(DamageModel, "Critical Stretch", CriticalStretch)

}  // namespace kerf
