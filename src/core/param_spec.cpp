#include "core/param_spec.hpp"

#include "core/errors.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace kerf {

namespace {

const char* type_name(ParamType t) {
  switch (t) {
    case ParamType::Double: return "a number";
    case ParamType::Int: return "an integer";
    case ParamType::Bool: return "true or false";
    case ParamType::String: return "a string";
    case ParamType::Expression: return "an expression of x, y, z, t (string or number)";
    case ParamType::List: return "a parameter list";
  }
  return "?";
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      size_t sub = prev[j - 1] + (std::tolower(a[i - 1]) == std::tolower(b[j - 1]) ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

// Parses a whole string as a double; nullopt if it is not one.
std::optional<double> parse_double(const std::string& s) {
  try {
    size_t used = 0;
    double v = std::stod(s, &used);
    while (used < s.size() && std::isspace(static_cast<unsigned char>(s[used]))) ++used;
    if (used == s.size()) return v;
  } catch (...) {
  }
  return std::nullopt;
}

std::string value_text(const Teuchos::ParameterEntry& e) {
  std::ostringstream os;
  e.leftshift(os, false);
  return os.str();
}

std::string format_bound(double v) { return format_number(v); }

// " > 0", " >= -1 and < 0.5", or "".
std::string range_text(const ParamSpec& p) {
  std::string r;
  if (std::isfinite(p.min)) r += std::string(p.min_exclusive ? " > " : " >= ") + format_bound(p.min);
  if (std::isfinite(p.max)) r += std::string(r.empty() ? " " : " and ") + (p.max_exclusive ? "< " : "<= ") + format_bound(p.max);
  return r;
}

}  // namespace

std::string format_number(double v) {
  for (int digits = 6; digits <= 17; ++digits) {
    std::ostringstream os;
    os.precision(digits);
    os << v;
    if (digits == 17 || std::stod(os.str()) == v) return os.str();
  }
  return std::to_string(v);
}

std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  size_t best_d = std::string::npos;
  for (const auto& c : candidates) {
    size_t d = edit_distance(word, c);
    if (d < best_d) best_d = d, best = c;
  }
  // A likely typo: at most a third of the word changed (and at least one edit allowed).
  size_t allowed = std::max<size_t>(2, word.size() / 3);
  if (best_d <= allowed) return best;
  // Same words, different case or spacing.
  for (const auto& c : candidates)
    if (lower(c) == lower(word)) return c;
  return "";
}

std::string did_you_mean_hint(const std::string& word, const std::vector<std::string>& candidates) {
  std::string m = did_you_mean(word, candidates);
  return m.empty() ? "" : " (did you mean '" + m + "'?)";
}

ComponentSpec& ComponentSpec::add(ParamSpec p) {
  params_.push_back(std::move(p));
  return *this;
}

ComponentSpec& ComponentSpec::required_double(const std::string& n, const std::string& unit, const std::string& doc,
                                              double min, bool min_exclusive) {
  ParamSpec p{n, ParamType::Double, true, "", unit, doc, min};
  p.min_exclusive = min_exclusive;
  return add(p);
}
ComponentSpec& ComponentSpec::optional_double(const std::string& n, double def, const std::string& unit,
                                              const std::string& doc, double min, bool min_exclusive) {
  ParamSpec p{n, ParamType::Double, false, format_bound(def), unit, doc, min};
  p.min_exclusive = min_exclusive;
  return add(p);
}
ComponentSpec& ComponentSpec::optional_int(const std::string& n, int def, const std::string& doc, int min) {
  return add({n, ParamType::Int, false, std::to_string(def), "", doc, double(min)});
}
ComponentSpec& ComponentSpec::required_int(const std::string& n, const std::string& doc, int min) {
  return add({n, ParamType::Int, true, "", "", doc, double(min)});
}
ComponentSpec& ComponentSpec::optional_bool(const std::string& n, bool def, const std::string& doc) {
  return add({n, ParamType::Bool, false, def ? "true" : "false", "", doc});
}
ComponentSpec& ComponentSpec::required_string(const std::string& n, const std::string& doc,
                                              std::vector<std::string> choices) {
  ParamSpec p{n, ParamType::String, true, "", "", doc};
  p.choices = std::move(choices);
  return add(p);
}
ComponentSpec& ComponentSpec::optional_string(const std::string& n, const std::string& def, const std::string& doc,
                                              std::vector<std::string> choices) {
  ParamSpec p{n, ParamType::String, false, def, "", doc};
  p.choices = std::move(choices);
  return add(p);
}
ComponentSpec& ComponentSpec::required_expression(const std::string& n, const std::string& unit,
                                                  const std::string& doc) {
  return add({n, ParamType::Expression, true, "", unit, doc});
}
ComponentSpec& ComponentSpec::sublist(const std::string& n, const std::string& doc, bool required) {
  return add({n, ParamType::List, required, "", "", doc});
}
ComponentSpec& ComponentSpec::allow_pattern(std::function<bool(const std::string&)> pred, const std::string& what) {
  patterns_.emplace_back(std::move(pred), what);
  return *this;
}

const ParamSpec* ComponentSpec::find(const std::string& n) const {
  for (const auto& p : params_)
    if (p.name == n) return &p;
  return nullptr;
}

void ComponentSpec::check(Teuchos::ParameterList& list, const std::string& path) const {
  std::vector<std::string> known;
  for (const auto& p : params_) known.push_back(p.name);

  // 1. Every name in the deck must be known.
  for (auto it = list.begin(); it != list.end(); ++it) {
    const std::string& n = list.name(it);
    if (find(n)) continue;
    bool matched = false;
    for (const auto& pat : patterns_) matched = matched || pat.first(n);
    if (matched) continue;
    throw DeckError(join_path(path, n), "unknown parameter for " + name_ + did_you_mean_hint(n, known));
  }

  // 2. Each declared parameter: present when required, right type, in range; defaults filled in.
  for (const auto& p : params_) {
    const std::string ppath = join_path(path, p.name);
    if (!list.isParameter(p.name)) {
      if (p.required) throw DeckError(ppath, "missing required parameter (" + std::string(type_name(p.type)) +
                                                 (p.unit.empty() ? "" : ", in " + p.unit) + ": " + p.doc + ")");
      if (p.default_text.empty() && p.type != ParamType::String) continue;
      switch (p.type) {
        case ParamType::Double: list.set(p.name, std::stod(p.default_text)); break;
        case ParamType::Int: list.set(p.name, std::stoi(p.default_text)); break;
        case ParamType::Bool: list.set(p.name, p.default_text == "true"); break;
        case ParamType::String:
        case ParamType::Expression: list.set(p.name, p.default_text); break;
        case ParamType::List: break;
      }
      continue;
    }
    const Teuchos::ParameterEntry& e = *list.getEntryPtr(p.name);
    const std::string shown = value_text(e);
    auto wrong_type = [&]() {
      return DeckError(ppath, "value '" + shown + "' is not " + type_name(p.type));
    };
    switch (p.type) {
      case ParamType::List:
        if (!e.isList()) throw wrong_type();
        break;
      case ParamType::Bool: {
        if (e.isType<bool>()) break;
        if (e.isType<std::string>()) {
          std::string s = lower(Teuchos::getValue<std::string>(e));
          if (s == "true" || s == "false") {
            list.set(p.name, s == "true");
            break;
          }
        }
        throw wrong_type();
      }
      case ParamType::String: {
        if (!e.isType<std::string>()) throw wrong_type();
        const std::string s = Teuchos::getValue<std::string>(e);
        if (!p.choices.empty() && std::find(p.choices.begin(), p.choices.end(), s) == p.choices.end()) {
          std::string all;
          for (const auto& c : p.choices) all += (all.empty() ? "'" : ", '") + c + "'";
          throw DeckError(ppath, "value '" + s + "' is not one of " + all + did_you_mean_hint(s, p.choices));
        }
        break;
      }
      case ParamType::Expression: {
        if (e.isType<std::string>()) break;
        if (e.isType<double>() || e.isType<int>()) {
          // A number where an expression is expected: keep it exact as text for the parser.
          std::ostringstream os;
          os.precision(17);
          if (e.isType<double>()) os << Teuchos::getValue<double>(e);
          else os << Teuchos::getValue<int>(e);
          list.set(p.name, os.str());
          break;
        }
        throw wrong_type();
      }
      case ParamType::Int: {
        long long v = 0;
        if (e.isType<int>()) v = Teuchos::getValue<int>(e);
        else if (e.isType<long long>()) v = Teuchos::getValue<long long>(e);
        else if (e.isType<std::string>()) {
          auto d = parse_double(Teuchos::getValue<std::string>(e));
          if (!d || *d != std::floor(*d)) throw wrong_type();
          v = static_cast<long long>(*d);
        } else throw wrong_type();
        if (double(v) < p.min || double(v) > p.max)
          throw DeckError(ppath, "value " + shown + " is out of range (expected >= " + format_bound(p.min) + ")");
        list.set(p.name, static_cast<int>(v));
        break;
      }
      case ParamType::Double: {
        double v = 0;
        if (e.isType<double>()) v = Teuchos::getValue<double>(e);
        else if (e.isType<int>()) v = Teuchos::getValue<int>(e);
        else if (e.isType<std::string>()) {
          auto d = parse_double(Teuchos::getValue<std::string>(e));
          if (!d) throw wrong_type();
          v = *d;
        } else throw wrong_type();
        if (!std::isfinite(v)) throw DeckError(ppath, "value " + shown + " is not a finite number");
        bool below = p.min_exclusive ? v <= p.min : v < p.min;
        bool above = p.max_exclusive ? v >= p.max : v > p.max;
        if (below || above) {
          std::string expected = std::string(p.min_exclusive ? "> " : ">= ") + format_bound(p.min);
          if (std::isfinite(p.max)) expected += std::string(p.max_exclusive ? " and < " : " and <= ") + format_bound(p.max);
          throw DeckError(ppath, "value " + shown + " is out of range (expected " + expected +
                                     (p.unit.empty() ? "" : ", in " + p.unit) + ")");
        }
        list.set(p.name, v);
        break;
      }
    }
  }
}

std::string ComponentSpec::reference() const {
  std::ostringstream os;
  os << name_ << "\n  " << doc_ << "\n";
  for (const auto& p : params_) {
    os << "  " << p.name << " (" << type_name(p.type);
    if (!p.unit.empty()) os << ", " << p.unit;
    if (p.required) os << ", required";
    else if (!p.default_text.empty()) os << ", default " << p.default_text;
    os << ")";
    os << range_text(p);
    if (!p.choices.empty()) {
      os << " one of:";
      for (const auto& c : p.choices) os << " '" << c << "'";
    }
    os << "\n      " << p.doc << "\n";
  }
  for (const auto& pat : patterns_) os << "  " << pat.second << "\n";
  return os.str();
}

std::string ComponentSpec::reference_markdown() const {
  std::ostringstream os;
  os << "### " << name_ << "\n\n" << doc_ << "\n\n";
  os << "| parameter | type | unit | default | range or choices | meaning |\n|---|---|---|---|---|---|\n";
  for (const auto& p : params_) {
    std::string choices;
    for (const auto& c : p.choices) choices += (choices.empty() ? "" : ", ") + ("`" + c + "`");
    const std::string range = range_text(p);
    os << "| `" << p.name << "` | " << type_name(p.type) << " | " << p.unit << " | "
       << (p.required ? "required" : p.default_text.empty() ? "—" : "`" + p.default_text + "`") << " | "
       << (choices.empty() ? (range.empty() ? "" : range.substr(1)) : choices) << " | " << p.doc << " |\n";
  }
  for (const auto& pat : patterns_) os << "| " << pat.second << " | | | | | |\n";
  os << "\n";
  return os.str();
}

double get_double(const Teuchos::ParameterList& list, const std::string& name, const std::string& path) {
  if (!list.isParameter(name)) throw DeckError(join_path(path, name), "missing required parameter");
  const auto& e = *list.getEntryPtr(name);
  if (e.isType<double>()) return Teuchos::getValue<double>(e);
  if (e.isType<int>()) return Teuchos::getValue<int>(e);
  if (e.isType<std::string>())
    if (auto d = parse_double(Teuchos::getValue<std::string>(e))) return *d;
  throw DeckError(join_path(path, name), "value '" + value_text(e) + "' is not a number");
}

int get_int(const Teuchos::ParameterList& list, const std::string& name, const std::string& path) {
  if (!list.isParameter(name)) throw DeckError(join_path(path, name), "missing required parameter");
  const auto& e = *list.getEntryPtr(name);
  if (e.isType<int>()) return Teuchos::getValue<int>(e);
  if (e.isType<long long>()) return static_cast<int>(Teuchos::getValue<long long>(e));
  if (e.isType<std::string>())
    if (auto d = parse_double(Teuchos::getValue<std::string>(e)); d && *d == std::floor(*d)) return int(*d);
  throw DeckError(join_path(path, name), "value '" + value_text(e) + "' is not an integer");
}

bool get_bool(const Teuchos::ParameterList& list, const std::string& name, const std::string& path) {
  if (!list.isParameter(name)) throw DeckError(join_path(path, name), "missing required parameter");
  const auto& e = *list.getEntryPtr(name);
  if (e.isType<bool>()) return Teuchos::getValue<bool>(e);
  if (e.isType<std::string>()) {
    std::string s = lower(Teuchos::getValue<std::string>(e));
    if (s == "true") return true;
    if (s == "false") return false;
  }
  throw DeckError(join_path(path, name), "value '" + value_text(e) + "' is not true or false");
}

std::string get_string(const Teuchos::ParameterList& list, const std::string& name, const std::string& path) {
  if (!list.isParameter(name)) throw DeckError(join_path(path, name), "missing required parameter");
  const auto& e = *list.getEntryPtr(name);
  if (e.isType<std::string>()) return Teuchos::getValue<std::string>(e);
  if (e.isType<double>() || e.isType<int>()) return value_text(e);
  throw DeckError(join_path(path, name), "value '" + value_text(e) + "' is not a string");
}

}  // namespace kerf
