#include "report.hpp"

#include <algorithm>
#include <cstdio>
#include <vector>

namespace kerf::diff {

namespace {

std::string format(const char* pattern, double value) {
  char text[64];
  std::snprintf(text, sizeof text, pattern, value);
  return text;
}

// One table row as text cells, so that column widths can follow the longest entry.
std::vector<std::string> row_cells(const QuantityResult& q) {
  const bool has_worst = q.worst_delta > 0.0;
  return {to_string(q.kind), q.name, q.tolerance.describe(),
          std::to_string(q.failures) + "/" + std::to_string(q.compared),
          has_worst ? format("%.6e", q.worst_delta) : "0",
          // 17 significant digits: enough to tell apart any two doubles that differ.
          has_worst ? format("%.17g", q.worst_value1) : "",
          has_worst ? format("%.17g", q.worst_value2) : "",
          has_worst && q.worst_step > 0 ? std::to_string(q.worst_step) : "",
          has_worst && q.worst_id != 0 ? std::to_string(q.worst_id) : "",
          q.failures > 0 ? "FAIL" : "ok"};
}

void print_table(std::ostream& out, const std::vector<std::vector<std::string>>& rows) {
  std::vector<std::size_t> widths(rows.front().size(), 0);
  for (const auto& row : rows) {
    for (std::size_t c = 0; c < row.size(); ++c) widths[c] = std::max(widths[c], row[c].size());
  }
  for (const auto& row : rows) {
    std::string line;
    for (std::size_t c = 0; c < row.size(); ++c) {
      line += row[c];
      if (c + 1 < row.size()) line += std::string(widths[c] - row[c].size() + 2, ' ');
    }
    out << line << '\n';
  }
}

}  // namespace

void print_report(std::ostream& out, const ReportHeader& header, const ComparisonResult& result) {
  out << "kerf-diff: FILE1 " << header.file1 << "\n"
      << "           FILE2 " << header.file2 << "\n"
      << "           command file "
      << (header.command_file.empty() ? "(none: all common variables)" : header.command_file)
      << "\n\n";

  std::vector<std::vector<std::string>> rows = {{"kind", "name", "tolerance", "failed/compared",
                                                 "worst diff", "FILE1 value", "FILE2 value", "step",
                                                 "id", "result"}};
  for (const QuantityResult& quantity : result.quantities) rows.push_back(row_cells(quantity));
  print_table(out, rows);

  for (const std::string& note : result.notes) out << "kerf-diff: note: " << note << '\n';
  for (const std::string& problem : result.problems) out << "kerf-diff: " << problem << '\n';
  if (result.failing_quantities() > 0) {
    out << "kerf-diff: " << result.failing_quantities() << " of " << result.quantities.size()
        << " quantities differ beyond tolerance\n";
  }
  out << (result.exit_code() == exit_status::match ? "kerf-diff: files match"
                                                   : "kerf-diff: files differ")
      << '\n';
}

}  // namespace kerf::diff
