// `Tension Compression Stretch`: a critical stretch in tension and another in compression
// (core/stretch_breaking.hpp). Kerf's; Peridigm has tension only (`Critical Stretch`). Rock under
// a disc cutter fails mostly by crushing beneath the tip and by tensile chipping beside it; one
// critical stretch cannot describe both (granite's compressive strength is about twelve times its
// tensile strength).
#include "core/errors.hpp"
#include "damage/damage_model.hpp"

namespace kerf {

namespace {

class TensionCompressionStretch : public DamageModel {
 public:
  static ComponentSpec spec() {
    return ComponentSpec("Tension Compression Stretch",
                         "a bond breaks once stretched past the critical stretch or shortened past the critical "
                         "compressive stretch (rock: crushing under a tool)")
        .required_string("Damage Model", "the damage model")
        .required_double("Critical Stretch", "", "tensile stretch at which a bond breaks", 0.0, true)
        .required_double("Critical Compressive Stretch", "",
                         "magnitude of the compressive stretch at which a bond breaks (below 1)", 0.0, true)
        .optional_bool("Verbose", false, "accepted for Peridigm-style decks");
  }
  TensionCompressionStretch(const Teuchos::ParameterList& p, const std::string& path)
      : limits_(StretchLimits::tension_compression(get_double(p, "Critical Stretch", path), compressive(p, path))) {}

  void declare_fields(FieldStore& f) const override { f.declare_bond_field(field::bond_damage); }

  long long update_bond_damage(const BlockContext& b) override {
    FieldStore& f = *b.fields;
    return break_bonds(b.begin, b.end, b.offsets, b.neighbors, f.get(field::coordinates), f.get(field::current_position),
                       limits_, f.bond(field::bond_damage));
  }
  const StretchLimits* stretch_limits() const override { return &limits_; }

 private:
  static double compressive(const Teuchos::ParameterList& p, const std::string& path) {
    const double s_c = get_double(p, "Critical Compressive Stretch", path);
    if (!(s_c < 1.0))
      throw DeckError(join_path(path, "Critical Compressive Stretch"),
                      "value " + format_number(s_c) + " must be below 1 (a bond cannot shorten past zero)");
    return s_c;
  }

  StretchLimits limits_;
};

}  // namespace

KERF_REGISTER(DamageModel, "Tension Compression Stretch", TensionCompressionStretch)

}  // namespace kerf
