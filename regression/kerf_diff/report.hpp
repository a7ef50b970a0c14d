// The human-readable result: one table row per compared quantity, then problems and a verdict.
#pragma once

#include <ostream>
#include <string>

#include "compare.hpp"

namespace kerf::diff {

struct ReportHeader {
  std::string file1;
  std::string file2;
  std::string command_file;  // empty: none given
};

// Ends with "kerf-diff: files match" or "kerf-diff: files differ".
void print_report(std::ostream& out, const ReportHeader& header, const ComparisonResult& result);

}  // namespace kerf::diff
