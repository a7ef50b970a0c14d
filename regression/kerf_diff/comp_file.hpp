// What to compare and how closely: the contents of an exodiff command (".comp") file.
//
// Syntax (exodiff's; keywords case-insensitive and abbreviable as in exodiff, '#' starts a
// comment):
//   DEFAULT TOLERANCE [type] value [floor f]
//   COORDINATES [type value] [floor f]
//   TIME STEPS [type value] [floor f]
//   GLOBAL|NODAL|ELEMENT VARIABLES [(all)] [type value] [floor f]
//   <indent> name [type] [value] [floor f]     one variable of the section above
//   <indent> !name                             excluded (with "(all)", or alone)
// with type one of absolute, relative, combined, ignore.
#pragma once

#include <istream>
#include <stdexcept>
#include <string>
#include <vector>

#include "tolerance.hpp"

namespace kerf::diff {

struct CompFileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct VariableRule {
  std::string name;
  Tolerance tolerance;
};

// The variables of one kind (global, nodal or element) to compare.
struct VariableSelection {
  // Compare every variable of this kind that both files have (listed ones with their own
  // tolerance). exodiff's rule: a section header with no names under it means all.
  bool compare_all = false;
  Tolerance default_tolerance;  // for variables compared but not listed
  std::vector<VariableRule> listed;
  std::vector<std::string> excluded;  // the "!name" entries

  // A section that compares nothing: what exodiff does for a kind the command file never names.
  bool empty() const { return !compare_all && listed.empty(); }
};

struct ComparisonSpec {
  // exodiff's compiled-in defaults, which also apply to anything a command file leaves out.
  Tolerance coordinates{ToleranceType::Absolute, 1.0e-6, 0.0};
  Tolerance time_steps{ToleranceType::Relative, 1.0e-6, 0.0};
  VariableSelection global, nodal, element;
};

// No command file: every variable both files have, at relative 1e-6 (exodiff without -f).
ComparisonSpec compare_everything();

// Throws CompFileError naming source and line on anything it cannot read or does not support.
ComparisonSpec parse_comp(std::istream& in, const std::string& source_name);
ComparisonSpec parse_comp_file(const std::string& path);

}  // namespace kerf::diff
