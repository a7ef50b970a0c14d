// End to end: the `kerf` executable on small decks written into a temp folder. A bad deck must
// exit with code 2, name the deck path of the problem on stderr, and write no output file.
#include "test_support.hpp"

#include <exodusII.h>
#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>

using kerf_test::replace_once;
using kerf_test::run_kerf;
using kerf_test::TempDir;

namespace {

struct CliCase {
  const char* name;
  bool xml;
  const char* from;
  const char* to;
  const char* expect;  // stderr must contain this (the path and the gist)
};

}  // namespace

TEST(KerfCli, Help) {
  TempDir dir;
  const auto r = run_kerf({"--help"}, dir.path());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("usage: kerf"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("'Elastic'"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("'Elastic Bond Based'"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("'Verlet'"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("'Critical Stretch'"), std::string::npos) << r.out;
}

TEST(KerfCli, ParametersOfAComponent) {
  TempDir dir;
  const auto r = run_kerf({"--parameters", "Elastic"}, dir.path());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("Bulk Modulus"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Density (a number, kg/m^3, required)"), std::string::npos) << r.out;
  const auto v = run_kerf({"--parameters", "Verlet"}, dir.path());
  EXPECT_EQ(v.exit_code, 0);
  EXPECT_NE(v.out.find("Fixed dt"), std::string::npos) << v.out;
}

TEST(KerfCli, ParametersOfAnUnknownComponent) {
  TempDir dir;
  const auto r = run_kerf({"--parameters", "Nope"}, dir.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("no component named 'Nope'"), std::string::npos) << r.out;
}

TEST(KerfCli, BadCommandLines) {
  TempDir dir;
  EXPECT_EQ(run_kerf({"--frobnicate"}, dir.path()).exit_code, 2);
  const auto r = run_kerf({"--quiet", "missing.yaml"}, dir.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("cannot open deck file 'missing.yaml'"), std::string::npos) << r.err;
  const auto v = run_kerf({"--version"}, dir.path());
  EXPECT_EQ(v.exit_code, 0);
  EXPECT_EQ(v.out.rfind("kerf ", 0), 0u) << v.out;
}

TEST(KerfCli, ValidDecksRunAndWriteTheirOutput) {
  // The counterpart of the failure cases below: the same decks, unbroken, do write a file.
  for (bool xml : {false, true}) {
    TempDir dir;
    const std::string deck = xml ? "deck.xml" : "deck.yaml";
    kerf_test::write_file(dir.file(deck), xml ? kerf_test::valid_xml_deck("result") : kerf_test::valid_yaml_deck("result"));
    const auto r = run_kerf({deck, "--quiet"}, dir.path());
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{deck, "result.e"})) << deck;
  }
}

TEST(KerfCli, OutputDirAndCheckMode) {
  TempDir dir, out;
  kerf_test::write_file(dir.file("deck.yaml"), kerf_test::valid_yaml_deck("result"));
  const auto c = run_kerf({"deck.yaml", "--check"}, dir.path());
  EXPECT_EQ(c.exit_code, 0) << c.err;
  EXPECT_NE(c.out.find("deck.yaml is valid"), std::string::npos) << c.out;
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{"deck.yaml"}));  // --check writes nothing
  const auto r = run_kerf({dir.file("deck.yaml"), "--quiet", "--output-dir", out.path()}, dir.path());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(out.entries(), (std::vector<std::string>{"result.e"}));
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{"deck.yaml"}));
}

class KerfCliDeckError : public ::testing::TestWithParam<CliCase> {};

TEST_P(KerfCliDeckError, ExitsTwoNamesPathWritesNothing) {
  const CliCase& c = GetParam();
  TempDir dir;
  const std::string deck = c.xml ? "deck.xml" : "deck.yaml";
  const std::string text = c.xml ? kerf_test::valid_xml_deck("result") : kerf_test::valid_yaml_deck("result");
  kerf_test::write_file(dir.file(deck), replace_once(text, c.from, c.to));
  const auto r = run_kerf({deck}, dir.path());  // not --check: a real run must stop before any output
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("kerf: error in " + deck + ": "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(c.expect), std::string::npos) << r.err;
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{deck})) << "output written for a bad deck";
}

const CliCase kCliCases[] = {
    {"YamlMisspelledParameter", false, "Bulk Modulus:", "Bulk Modulous:",
     "Materials/My Material/Bulk Modulous: unknown parameter for Elastic (did you mean 'Bulk Modulus'?)"},
    {"XmlMisspelledParameter", true, "name=\"Bulk Modulus\"", "name=\"Bulk Modulous\"",
     "Materials/My Material/Bulk Modulous: unknown parameter for Elastic (did you mean 'Bulk Modulus'?)"},
    {"YamlWrongType", false, "Density: 7800.0", "Density: abc", "Materials/My Material/Density: value 'abc' is not a number"},
    {"XmlMissingRequired", true, "<Parameter name=\"Density\" type=\"double\" value=\"7800.0\"/>", "",
     "Materials/My Material/Density: missing required parameter"},
    {"YamlNegativeHorizon", false, "Horizon: 1.5", "Horizon: -1.5", "Horizon: horizon -1.5 at point 1 of block 'block_1' must be a positive number"},
    {"XmlZeroDensity", true, "name=\"Density\" type=\"double\" value=\"7800.0\"",
     "name=\"Density\" type=\"double\" value=\"0.0\"", "Materials/My Material/Density: value 0 is out of range"},
    {"XmlNegativeModulus", true, "value=\"130.0e9\"", "value=\"-130.0e9\"", "Materials/My Material/Bulk Modulus: value"},
    {"YamlFinalBeforeInitial", false, "Final Time: 0.00003", "Final Time: -0.00003",
     "Solver/Final Time: value -3e-05 must be greater than Initial Time 0"},
    {"XmlUnknownModel", true, "value=\"Elastic\"", "value=\"elastic bond based\"",
     "did you mean 'Elastic Bond Based'?"},
    {"YamlBlockNotInMesh", false, "Block Names: \"block_1\"", "Block Names: \"block_1 block_7\"",
     "Blocks/My Group of Blocks/Block Names: the mesh has no block 'block_7'"},
    {"XmlNodeSetNotInMesh", true, "name=\"Node Set\" type=\"string\" value=\"Left Node Set\"",
     "name=\"Node Set\" type=\"string\" value=\"Right Node Set\"",
     "Boundary Conditions/Left Velocity/Node Set: no node set named 'Right Node Set'"},
    {"YamlUnknownOutputVariable", false, "Displacement: true", "Displacment: true",
     "Output/Output Variables/Displacment: unknown output variable (did you mean 'Displacement'?)"},
    {"YamlOutputNoModelComputes", false, "Material Model: \"Elastic\"", "Material Model: \"Elastic Bond Based\"",
     "Output Variables/Dilatation: no model of this deck computes Dilatation"},
};

INSTANTIATE_TEST_SUITE_P(Deck, KerfCliDeckError, ::testing::ValuesIn(kCliCases),
                         [](const ::testing::TestParamInfo<CliCase>& i) { return std::string(i.param.name); });

// The times of the records of an Exodus file.
static std::vector<double> record_times(const std::string& file) {
  int cpu = 8, io = 0;
  float version = 0;
  const int exo = ex_open(file.c_str(), EX_READ, &cpu, &io, &version);
  if (exo < 0) return {};
  std::vector<double> times(static_cast<size_t>(ex_inquire_int(exo, EX_INQ_TIME)));
  if (!times.empty()) ex_get_all_times(exo, times.data());
  ex_close(exo);
  return times;
}

TEST(KerfCli, OutputWindowAndFrequency) {
  // 3 steps of 1e-5 s, frequency 1: records at steps 0..3. Peridigm's window counts the initial
  // state as 1: Initial Output Step 2 and Final Output Step 3 keep steps 1 and 2 only.
  TempDir dir;
  std::string deck = kerf_test::valid_yaml_deck("window");
  deck = replace_once(deck, "    Output Frequency: 1\n",
                      "    Output Frequency: 1\n    Initial Output Step: 2\n    Final Output Step: 3\n");
  kerf_test::write_file(dir.file("deck.yaml"), deck);
  const auto r = run_kerf({"deck.yaml", "--quiet"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<double> t = record_times(dir.file("window.e"));
  ASSERT_EQ(t.size(), 2u);
  EXPECT_DOUBLE_EQ(t[0], 1e-5);
  EXPECT_DOUBLE_EQ(t[1], 2e-5);

  TempDir every_other;
  deck = replace_once(kerf_test::valid_yaml_deck("freq2"), "    Output Frequency: 1\n", "    Output Frequency: 2\n");
  kerf_test::write_file(every_other.file("deck.yaml"), deck);
  ASSERT_EQ(run_kerf({"deck.yaml", "--quiet"}, every_other.path()).exit_code, 0);
  const std::vector<double> t2 = record_times(every_other.file("freq2.e"));
  ASSERT_EQ(t2.size(), 2u);  // steps 0 and 2; the last step (3) is not forced, as in Peridigm
  EXPECT_DOUBLE_EQ(t2[0], 0.0);
  EXPECT_DOUBLE_EQ(t2[1], 2e-5);
}

// Block_Data on a vector: the internal forces of a free body sum to zero (Newton's third law),
// while the sum of their magnitudes does not; Minimum/Maximum of a scalar bracket its values.
TEST(KerfCli, BlockDataOfAVectorSumsInternalForcesToZero) {
  TempDir dir;
  std::string deck = kerf_test::valid_yaml_deck("blockdata");
  deck = replace_once(deck, "  Solver:\n", R"(  Compute Class Parameters:
    Total Force:
      Compute Class: "Block_Data"
      Calculation Type: "Sum"
      Block: "block_1"
      Variable: "Force"
      Output Label: "Total_Force"
    Largest Dilatation:
      Compute Class: "Block_Data"
      Calculation Type: "Maximum"
      Block: "block_1"
      Variable: "Dilatation"
      Output Label: "Max_Dilatation"
  Solver:
)");
  deck = replace_once(deck, "      Dilatation: true\n",
                      "      Dilatation: true\n      Force: true\n      Total_Force: true\n      Max_Dilatation: true\n");
  kerf_test::write_file(dir.file("deck.yaml"), deck);
  const auto r = run_kerf({"deck.yaml", "--quiet"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  int cpu = 8, io = 0;
  float version = 0;
  const int exo = ex_open(dir.file("blockdata.e").c_str(), EX_READ, &cpu, &io, &version);
  ASSERT_GE(exo, 0);
  int nglobal = 0;
  ex_get_variable_param(exo, EX_GLOBAL, &nglobal);
  ASSERT_EQ(nglobal, 4);  // Total_ForceX, Y, Z, Max_Dilatation
  std::vector<double> g(4), fx(4);
  const int last = static_cast<int>(ex_inquire_int(exo, EX_INQ_TIME));
  ex_get_var(exo, last, EX_GLOBAL, 1, 0, 4, g.data());
  ex_get_var(exo, last, EX_NODAL, 4, 1, 4, fx.data());  // ForceX: nodal variables DisplacementX, Y, Z, ForceX, ...
  ex_close(exo);
  double largest = 0;
  for (double f : fx) largest = std::max(largest, std::fabs(f));
  EXPECT_GT(largest, 0.0);
  EXPECT_LT(std::fabs(g[0]), 1e-12 * largest) << "sum of internal forces " << g[0] << ", largest " << largest;
  EXPECT_GT(g[3], 0.0);  // the bar stretches: some dilatation is positive
}
