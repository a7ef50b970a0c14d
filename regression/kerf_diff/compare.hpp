// The comparison engine: two files read into ExodusData, compared as a ComparisonSpec says.
//
// Nodes and elements are matched by their ids (the number maps), not by position in the file,
// so files written by different numbers of ranks, in another order or with another block
// layout compare equal when their values are. Time steps are matched by position.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "comp_file.hpp"
#include "exodus_reader.hpp"
#include "tolerance.hpp"

namespace kerf::diff {

// kerf-diff's exit statuses.
namespace exit_status {
constexpr int match = 0;
constexpr int differ = 1;
// Could not compare as asked: unreadable input, bad command file, a listed variable missing,
// different numbers of time steps or of nodes/elements, different ids.
constexpr int error = 2;
}  // namespace exit_status

enum class Quantity { Coordinate, Time, Global, Nodal, Element };
const char* to_string(Quantity kind);

// The outcome for one compared quantity (a coordinate axis, the time values, one variable).
struct QuantityResult {
  Quantity kind = Quantity::Nodal;
  std::string name;
  Tolerance tolerance;
  std::size_t compared = 0;  // value pairs compared
  std::size_t failures = 0;  // pairs beyond the tolerance
  // The largest difference, in the tolerance's own measure, and where it is. worst_step counts
  // from 1 (0 for coordinates); worst_id is the node or element id (0 for time and globals).
  double worst_delta = 0.0;
  double worst_value1 = 0.0;
  double worst_value2 = 0.0;
  int worst_step = 0;
  int64_t worst_id = 0;
};

struct ComparisonResult {
  std::vector<QuantityResult> quantities;
  // Why the comparison is incomplete (missing variables, mismatched counts or ids): exit 2.
  std::vector<std::string> problems;
  // Worth saying but not a difference, e.g. a variable only one file has when comparing all.
  std::vector<std::string> notes;

  std::size_t failing_quantities() const;
  int exit_code() const;
};

ComparisonResult compare(const ExodusData& file1, const ExodusData& file2,
                         const ComparisonSpec& spec);

}  // namespace kerf::diff
