// kerf-diff's command line end to end: exit statuses, the report, Peridigm's gold files.
#include "cli.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <iterator>
#include <sstream>

#include "compare.hpp"
#include "test_files.hpp"

namespace kerf::diff {
namespace {

using test_files::make_model;
using test_files::variable;

struct CliRun {
  int status = -1;
  std::string out;
  std::string err;
};

CliRun run(const std::vector<std::string>& args) {
  std::ostringstream out;
  std::ostringstream err;
  CliRun result;
  result.status = run_kerf_diff(args, out, err);
  result.out = out.str();
  result.err = err.str();
  return result;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// The report's table row for a quantity, split into its blank-separated words.
std::vector<std::string> row_of(const std::string& report, const std::string& name) {
  std::istringstream lines(report);
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::vector<std::string> row{std::istream_iterator<std::string>(words), {}};
    if (row.size() > 1 && row[1] == name) return row;
  }
  return {};
}

bool ends_with(const std::string& text, const std::string& tail) {
  return text.size() >= tail.size() &&
         text.compare(text.size() - tail.size(), tail.size(), tail) == 0;
}

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    same_ = scratch_.file("same.e");
    other_ = scratch_.file("other.e");
    const ExodusData model = make_model({1, 2, 3}, 3);
    ExodusData changed = model;
    variable(changed.nodal, "DisplacementX").values[1][2] += 1.0e-6;  // step 2, id 3
    test_files::write_exodus(same_, model);
    test_files::write_exodus(other_, changed);
    comp_ = scratch_.write_text("case.comp",
                                "DEFAULT TOLERANCE absolute 1.0E-9\n"
                                "NODAL VARIABLES absolute 1.0E-12\n"
                                "\tDisplacementX   absolute 1.0E-9\n");
  }

  test_files::ScratchDir scratch_;
  std::string same_, other_, comp_;
};

TEST_F(Cli, IdenticalFilesMatch) {
  const CliRun result = run({"-stat", "-f", comp_, same_, same_});
  EXPECT_EQ(result.status, exit_status::match) << result.out << result.err;
  EXPECT_TRUE(ends_with(result.out, "kerf-diff: files match\n")) << result.out;
  EXPECT_TRUE(contains(result.out, "DisplacementX")) << result.out;
}

TEST_F(Cli, DifferentValuesDiffer) {
  const CliRun result = run({"-f", comp_, same_, other_});
  EXPECT_EQ(result.status, exit_status::differ) << result.out << result.err;
  EXPECT_TRUE(ends_with(result.out, "kerf-diff: files differ\n")) << result.out;
  // kind, name, tolerance (2 words), failed/compared, worst diff, the two values, step, id, result
  const std::vector<std::string> row = row_of(result.out, "DisplacementX");
  ASSERT_EQ(row.size(), 11u) << result.out;
  EXPECT_EQ(row[0], "nodal");
  EXPECT_EQ(row[2] + " " + row[3], "absolute 1e-09");
  EXPECT_EQ(row[4], "1/9");
  EXPECT_NEAR(std::stod(row[5]), 1.0e-6, 1.0e-12);
  EXPECT_NEAR(std::stod(row[7]) - std::stod(row[6]), 1.0e-6, 1.0e-12);
  EXPECT_EQ(row[8], "2");  // step
  EXPECT_EQ(row[9], "3");  // node id
  EXPECT_EQ(row[10], "FAIL");
}

TEST_F(Cli, WithoutACommandFileComparesEverything) {
  const CliRun result = run({same_, other_});
  EXPECT_EQ(result.status, exit_status::match) << result.out;  // 1e-6 on ~0.5: within relative 1e-6
  EXPECT_TRUE(contains(result.out, "Weighted_Volume")) << result.out;
  EXPECT_TRUE(contains(result.out, "(none: all common variables)")) << result.out;
}

TEST_F(Cli, ProblemsExitWithTwo) {
  const std::string missing_variable =
      scratch_.write_text("missing.comp", "NODAL VARIABLES\n\tNo_Such_Variable\n");
  const CliRun missing = run({"-f", missing_variable, same_, other_});
  EXPECT_EQ(missing.status, exit_status::error);
  EXPECT_TRUE(contains(missing.out, "\"No_Such_Variable\" is not in either file")) << missing.out;
  EXPECT_TRUE(ends_with(missing.out, "kerf-diff: files differ\n")) << missing.out;

  const CliRun unreadable = run({same_, scratch_.file("absent.e")});
  EXPECT_EQ(unreadable.status, exit_status::error);
  EXPECT_TRUE(contains(unreadable.err, "cannot open")) << unreadable.err;

  const std::string bad = scratch_.write_text("bad.comp", "NODAL VARIABLES relative\n");
  const CliRun bad_comp = run({"-f", bad, same_, same_});
  EXPECT_EQ(bad_comp.status, exit_status::error);
  EXPECT_TRUE(contains(bad_comp.err, "bad command file")) << bad_comp.err;

  EXPECT_EQ(run({same_}).status, exit_status::error);
  EXPECT_EQ(run({"-x", same_, same_}).status, exit_status::error);
  EXPECT_EQ(run({same_, same_, "-f"}).status, exit_status::error);
  EXPECT_EQ(run({"--help"}).status, exit_status::match);
}

// Peridigm's own gold files, compared with themselves and with copies rewritten here.
class GoldFiles : public ::testing::TestWithParam<const char*> {
 protected:
  std::filesystem::path case_path(const std::string& suffix) const {
    const std::filesystem::path base = std::filesystem::path(KERF_PERIDIGM_CASES_DIR) / GetParam();
    return base.string() + suffix;
  }
  test_files::ScratchDir scratch_;
};

TEST_P(GoldFiles, MatchItselfAndARewrittenCopy) {
  const std::string gold = case_path("_gold.e").string();
  const std::string comp = case_path(".comp").string();
  if (!std::filesystem::exists(gold)) GTEST_SKIP() << "no " << gold;
  const CliRun self = run({"-stat", "-f", comp, gold, gold});
  EXPECT_EQ(self.status, exit_status::match) << self.out << self.err;

  // Through the test writer (another block layout, nodes reversed): still the same values.
  const ExodusData data = read_exodus(gold);
  ExodusData copy = data;
  copy.node_ids.assign(data.node_ids.rbegin(), data.node_ids.rend());
  for (auto& axis : copy.coordinates) std::reverse(axis.begin(), axis.end());
  for (Variable& nodal : copy.nodal) {
    for (auto& step : nodal.values) std::reverse(step.begin(), step.end());
  }
  const std::string rewritten = scratch_.file("copy.e");
  test_files::write_exodus(rewritten, copy);
  const CliRun copied = run({"-f", comp, gold, rewritten});
  EXPECT_EQ(copied.status, exit_status::match) << copied.out << copied.err;

  // A change just beyond DisplacementX's tolerance at the last step, on the first node.
  Variable& displacement = variable(copy.nodal, "DisplacementX");
  displacement.values.back().back() += 1.0e-6;
  test_files::write_exodus(rewritten, copy);
  const CliRun changed = run({"-f", comp, gold, rewritten});
  EXPECT_EQ(changed.status, exit_status::differ) << changed.out << changed.err;
  const std::vector<std::string> row = row_of(changed.out, "DisplacementX");
  ASSERT_EQ(row.size(), 11u) << changed.out;
  EXPECT_EQ(row[4], "1/" + std::to_string(data.times.size() * data.node_ids.size()));
  EXPECT_EQ(row[8], std::to_string(data.times.size()));
  EXPECT_EQ(row[9], std::to_string(data.node_ids.front()));
}

INSTANTIATE_TEST_SUITE_P(Peridigm, GoldFiles,
                         ::testing::Values("verification/Compression_2x1x1/Compression_2x1x1",
                                           "regression/WaveInBar/WaveInBar"),
                         [](const auto& test) {
                           return std::filesystem::path(test.param).filename().string();
                         });

}  // namespace
}  // namespace kerf::diff
