#pragma once
// Parameter specifications: every component (material, damage model, BC, solver, ...) declares the
// parameters it accepts — name, type, default, unit, one-line meaning, range — and the deck is
// checked against them before any work starts (MOOSE's validParams idea).
#include <Teuchos_ParameterList.hpp>

#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace kerf {

enum class ParamType { Double, Int, Bool, String, Expression, List };

struct ParamSpec {
  std::string name;
  ParamType type = ParamType::Double;
  bool required = false;
  std::string default_text;  // shown in the reference; empty when required or none
  std::string unit;          // "Pa", "kg/m^3", "m", "s", "" for dimensionless
  std::string doc;
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_exclusive = false;  // e.g. moduli must be > 0, not >= 0
  bool max_exclusive = false;
  std::vector<std::string> choices;  // for String parameters with a fixed vocabulary
};

// The parameters of one component. `open_lists`: names of sublists this spec does not check itself
// (checked by another spec, e.g. a solver's "Verlet" list).
class ComponentSpec {
 public:
  ComponentSpec() = default;
  ComponentSpec(std::string name, std::string doc) : name_(std::move(name)), doc_(std::move(doc)) {}

  ComponentSpec& add(ParamSpec p);
  ComponentSpec& required_double(const std::string& n, const std::string& unit, const std::string& doc,
                                 double min = -std::numeric_limits<double>::infinity(), bool min_exclusive = false);
  ComponentSpec& optional_double(const std::string& n, double def, const std::string& unit, const std::string& doc,
                                 double min = -std::numeric_limits<double>::infinity(), bool min_exclusive = false);
  ComponentSpec& optional_int(const std::string& n, int def, const std::string& doc, int min = 0);
  ComponentSpec& required_int(const std::string& n, const std::string& doc, int min = 0);
  ComponentSpec& optional_bool(const std::string& n, bool def, const std::string& doc);
  ComponentSpec& required_string(const std::string& n, const std::string& doc, std::vector<std::string> choices = {});
  ComponentSpec& optional_string(const std::string& n, const std::string& def, const std::string& doc,
                                 std::vector<std::string> choices = {});
  ComponentSpec& required_expression(const std::string& n, const std::string& unit, const std::string& doc);
  // Sublists the component accepts; their contents are checked elsewhere (or by `sub`).
  ComponentSpec& sublist(const std::string& n, const std::string& doc, bool required = false);
  // Accept any further name matching the predicate (e.g. "... Node Set" entries).
  ComponentSpec& allow_pattern(std::function<bool(const std::string&)> pred, const std::string& what);

  const std::string& name() const { return name_; }
  const std::string& doc() const { return doc_; }
  const std::vector<ParamSpec>& params() const { return params_; }
  const ParamSpec* find(const std::string& n) const;

  // Checks `list` (found at deck path `path`) and fills in defaults. Throws DeckError naming the
  // full path of the first problem found.
  void check(Teuchos::ParameterList& list, const std::string& path) const;

  // Human-readable reference (for `kerf --parameters NAME`), and the same as a Markdown table
  // (docs/parameters.md is generated from it, so the docs cannot drift from the code).
  std::string reference() const;
  std::string reference_markdown() const;

 private:
  std::string name_, doc_;
  std::vector<ParamSpec> params_;
  std::vector<std::pair<std::function<bool(const std::string&)>, std::string>> patterns_;
};

// Closest candidate by edit distance, or "" if nothing is close enough to be a likely typo.
std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates);
// " (did you mean 'X'?)" or "".
std::string did_you_mean_hint(const std::string& word, const std::vector<std::string>& candidates);

// The shortest decimal text that reads back as exactly `v` (for messages and defaults).
std::string format_number(double v);

// Path join: "Materials" + "steel" -> "Materials/steel".
inline std::string join_path(const std::string& a, const std::string& b) { return a.empty() ? b : a + "/" + b; }

// Typed getters that accept what XML and YAML readers produce for the same deck (a YAML "1.0e9"
// may arrive as double or string; an int where a double is expected is fine).
double get_double(const Teuchos::ParameterList& list, const std::string& name, const std::string& path);
int get_int(const Teuchos::ParameterList& list, const std::string& name, const std::string& path);
bool get_bool(const Teuchos::ParameterList& list, const std::string& name, const std::string& path);
std::string get_string(const Teuchos::ParameterList& list, const std::string& name, const std::string& path);

}  // namespace kerf
