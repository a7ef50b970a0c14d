#include "comp_file.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <optional>

namespace kerf::diff {

ComparisonSpec compare_everything() {
  ComparisonSpec spec;
  for (VariableSelection* kind : {&spec.global, &spec.nodal, &spec.element}) {
    kind->compare_all = true;
  }
  return spec;
}

namespace {

std::string lowercase(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

// exodiff accepts any prefix of a keyword at least `shortest` characters long ("abs", "coord").
bool abbreviates(const std::string& token, const std::string& keyword, std::size_t shortest) {
  const std::string word = lowercase(token);
  return word.size() >= shortest && word.size() <= keyword.size() &&
         keyword.compare(0, word.size(), word) == 0;
}

std::optional<ToleranceType> tolerance_type(const std::string& token) {
  if (abbreviates(token, "absolute", 3)) return ToleranceType::Absolute;
  if (abbreviates(token, "relative", 3)) return ToleranceType::Relative;
  if (abbreviates(token, "combined", 3)) return ToleranceType::Combined;
  if (abbreviates(token, "ignore", 3)) return ToleranceType::Ignore;
  return std::nullopt;
}

std::optional<double> number(const std::string& token) {
  char* end = nullptr;
  const double value = std::strtod(token.c_str(), &end);
  if (token.empty() || *end != '\0') return std::nullopt;
  return value;
}

// Reads a command file line by line, reporting errors with the line they are on.
class CompParser {
 public:
  explicit CompParser(std::string source) : source_(std::move(source)) {}

  ComparisonSpec parse(std::istream& in) {
    std::string line;
    while (std::getline(in, line)) {
      ++line_number_;
      parse_line(line);
    }
    for (VariableSelection* kind : {&spec_.global, &spec_.nodal, &spec_.element}) {
      finish_section(*kind);
    }
    return spec_;
  }

 private:
  [[noreturn]] void fail(const std::string& message) const {
    throw CompFileError(source_ + ":" + std::to_string(line_number_) + ": " + message);
  }

  // Whitespace, '=' and ',' separate tokens (as in exodiff); '#' comments out the rest of a line.
  static std::vector<std::string> tokenize(const std::string& line) {
    std::vector<std::string> tokens;
    std::string token;
    for (char c : line.substr(0, line.find('#'))) {
      if (std::isspace(static_cast<unsigned char>(c)) || c == '=' || c == ',') {
        if (!token.empty()) tokens.push_back(token);
        token.clear();
      } else {
        token += c;
      }
    }
    if (!token.empty()) tokens.push_back(token);
    return tokens;
  }

  void parse_line(const std::string& line) {
    const std::vector<std::string> tokens = tokenize(line);
    if (tokens.empty()) return;  // Blank and comment lines do not end a variable list.
    const bool indented = line[0] == ' ' || line[0] == '\t';
    if (indented) {
      parse_variable(tokens);
    } else {
      parse_header(tokens);
    }
  }

  void parse_header(const std::vector<std::string>& tokens) {
    const std::string& first = tokens[0];
    const std::string second = tokens.size() > 1 ? tokens[1] : "";
    section_ = nullptr;
    if (abbreviates(first, "default", 3) && abbreviates(second, "tolerance", 3)) {
      default_ = parse_tolerance(tokens, 2, default_, /*value_required=*/true);
      default_given_ = true;
    } else if (abbreviates(first, "coordinates", 4)) {
      // exodiff: coordinates fall back to absolute 1e-6, not to relative, unless a default was set.
      const Tolerance base = default_given_ ? default_ : ComparisonSpec{}.coordinates;
      spec_.coordinates = parse_tolerance(tokens, 1, base, false);
    } else if (lowercase(first) == "time" && abbreviates(second, "steps", 4)) {
      spec_.time_steps = parse_tolerance(tokens, 2, default_, false);
    } else if (abbreviates(second, "variables", 3) && variable_kind(first) != nullptr) {
      begin_section(*variable_kind(first), tokens);
    } else {
      fail("unknown or unsupported command \"" + first + (second.empty() ? "" : " " + second) +
           "\"");
    }
  }

  VariableSelection* variable_kind(const std::string& word) {
    if (abbreviates(word, "global", 4)) return &spec_.global;
    if (abbreviates(word, "nodal", 4)) return &spec_.nodal;
    if (abbreviates(word, "element", 4)) return &spec_.element;
    return nullptr;
  }

  void begin_section(VariableSelection& kind, const std::vector<std::string>& tokens) {
    std::size_t next = 2;
    if (next < tokens.size() &&
        (lowercase(tokens[next]) == "(all)" || lowercase(tokens[next]) == "all")) {
      kind.compare_all = true;
      ++next;
    }
    kind.default_tolerance = parse_tolerance(tokens, next, default_, false);
    named_sections_.push_back(&kind);
    section_ = &kind;
  }

  void parse_variable(const std::vector<std::string>& tokens) {
    if (section_ == nullptr) {
      fail("indented name \"" + tokens[0] + "\" is not under a VARIABLES line");
    }
    const std::string& name = tokens[0];
    if (name[0] == '!') {
      if (name.size() == 1) fail("\"!\" without a variable name");
      section_->excluded.push_back(name.substr(1));
      return;
    }
    for (const VariableRule& rule : section_->listed) {
      if (lowercase(rule.name) == lowercase(name)) fail("variable \"" + name + "\" listed twice");
    }
    section_->listed.push_back(
        {name, parse_tolerance(tokens, 1, section_->default_tolerance, false)});
  }

  // Parses "[type] [value] [floor f]" from tokens[first..]; what is not given comes from base.
  Tolerance parse_tolerance(const std::vector<std::string>& tokens, std::size_t first,
                            Tolerance base, bool value_required) const {
    std::size_t next = first;
    bool has_value = false;
    if (next < tokens.size() && tolerance_type(tokens[next])) {
      base.type = *tolerance_type(tokens[next++]);
      if (base.type == ToleranceType::Ignore) {
        base.value = 0.0;
        has_value = true;
      } else if (next >= tokens.size() || !number(tokens[next])) {
        fail("\"" + tokens[next - 1] + "\" needs a tolerance value after it");
      }
    }
    if (!has_value && next < tokens.size() && number(tokens[next])) {
      base.value = non_negative(tokens[next++]);
      has_value = true;
    }
    if (value_required && !has_value) fail("a tolerance value is required here");
    if (next < tokens.size() && abbreviates(tokens[next], "floor", 3)) {
      if (++next >= tokens.size() || !number(tokens[next])) fail("\"floor\" needs a value");
      base.floor = non_negative(tokens[next++]);
    }
    if (next < tokens.size()) fail("unexpected \"" + tokens[next] + "\"");
    return base;
  }

  double non_negative(const std::string& token) const {
    const double value = *number(token);
    if (!(value >= 0.0)) fail("tolerance \"" + token + "\" must be a non-negative number");
    return value;
  }

  // exodiff's rules once a section is read: names under it mean only those; none means all;
  // "!" exclusions alongside listed names need "(all)" to say which of the two is meant.
  void finish_section(VariableSelection& kind) const {
    const bool named =
        std::find(named_sections_.begin(), named_sections_.end(), &kind) != named_sections_.end();
    if (!named) return;
    if (!kind.compare_all && !kind.listed.empty() && !kind.excluded.empty()) {
      throw CompFileError(source_ +
                          ": listing variables and excluding others (\"!\") needs \"(all)\" on "
                          "the VARIABLES line");
    }
    if (kind.listed.empty()) kind.compare_all = true;
  }

  std::string source_;
  int line_number_ = 0;
  ComparisonSpec spec_;
  Tolerance default_;  // DEFAULT TOLERANCE so far; relative 1e-6 until given
  bool default_given_ = false;
  VariableSelection* section_ = nullptr;  // the VARIABLES section indented names belong to
  std::vector<const VariableSelection*> named_sections_;
};

}  // namespace

ComparisonSpec parse_comp(std::istream& in, const std::string& source_name) {
  return CompParser(source_name).parse(in);
}

ComparisonSpec parse_comp_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw CompFileError("cannot open command file \"" + path + "\"");
  return parse_comp(in, path);
}

}  // namespace kerf::diff
