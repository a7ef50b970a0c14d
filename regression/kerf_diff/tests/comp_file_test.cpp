#include "comp_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

namespace kerf::diff {
namespace {

ComparisonSpec parse_text(const std::string& text) {
  std::istringstream in(text);
  return parse_comp(in, "test.comp");
}

void expect_tolerance(const Tolerance& actual, ToleranceType type, double value, double floor) {
  EXPECT_EQ(actual.type, type) << actual.describe();
  EXPECT_DOUBLE_EQ(actual.value, value) << actual.describe();
  EXPECT_DOUBLE_EQ(actual.floor, floor) << actual.describe();
}

const VariableRule& rule(const VariableSelection& selection, const std::string& name) {
  for (const VariableRule& rule : selection.listed) {
    if (rule.name == name) return rule;
  }
  throw std::runtime_error("not listed: " + name);
}

std::filesystem::path peridigm_cases() { return KERF_PERIDIGM_CASES_DIR; }

TEST(CompFile, EveryPeridigmCommandFileParses) {
  if (!std::filesystem::is_directory(peridigm_cases())) GTEST_SKIP() << "no " << peridigm_cases();
  int parsed = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(peridigm_cases())) {
    if (entry.path().extension() != ".comp") continue;
    SCOPED_TRACE(entry.path().string());
    EXPECT_NO_THROW(parse_comp_file(entry.path().string()));
    ++parsed;
  }
  EXPECT_GT(parsed, 0);
}

TEST(CompFile, ReadsPeridigmsUsualLayout) {
  const auto path = peridigm_cases() / "verification/Compression_2x1x1/Compression_2x1x1.comp";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "no " << path;
  const ComparisonSpec spec = parse_comp_file(path.string());
  expect_tolerance(spec.coordinates, ToleranceType::Absolute, 1.0e-12, 0.0);
  expect_tolerance(spec.time_steps, ToleranceType::Absolute, 1.0e-14, 0.0);
  EXPECT_TRUE(spec.global.empty());  // not named: not compared
  EXPECT_FALSE(spec.nodal.compare_all);
  ASSERT_EQ(spec.nodal.listed.size(), 15u);
  expect_tolerance(rule(spec.nodal, "AccelerationZ").tolerance, ToleranceType::Absolute, 1.0e-9,
                   0.0);
  ASSERT_EQ(spec.element.listed.size(), 3u);
  expect_tolerance(rule(spec.element, "Stored_Elastic_Energy").tolerance, ToleranceType::Absolute,
                   1.0e-8, 0.0);
}

TEST(CompFile, HandWrittenFileGivesEachVariableItsTolerance) {
  const ComparisonSpec spec = parse_text(
      "# a comment line\n"
      "default tol relative 1e-8 floor 1e-14   # abbreviated, lower case\n"
      "COORD\n"
      "TIME STEPS\n"
      "GLOBAL VARIABLES\n"
      "NODAL VARIABLES (all) abs 1e-9\n"
      "# a comment inside the list does not end it\n"
      "\tVelocityX rel 1e-3\n"
      "\t!VelocityY\n"
      "\tDisplacementX floor 1e-10\n"
      "   DisplacementY 2e-9 floor 0     # indented with spaces, bare value\n"
      "\t#ForceX commented out\n"
      "\n"
      "ELEMENT VARIABLES combined 1e-6\n"
      "\tDamage ignore\n"
      "\tDilatation\n");
  // With a DEFAULT TOLERANCE before them, bare COORDINATES and TIME STEPS take it.
  expect_tolerance(spec.coordinates, ToleranceType::Relative, 1.0e-8, 1.0e-14);
  expect_tolerance(spec.time_steps, ToleranceType::Relative, 1.0e-8, 1.0e-14);
  EXPECT_TRUE(spec.global.compare_all);  // a header without names: all of that kind
  expect_tolerance(spec.global.default_tolerance, ToleranceType::Relative, 1.0e-8, 1.0e-14);

  EXPECT_TRUE(spec.nodal.compare_all);
  expect_tolerance(spec.nodal.default_tolerance, ToleranceType::Absolute, 1.0e-9, 1.0e-14);
  ASSERT_EQ(spec.nodal.listed.size(), 3u);
  expect_tolerance(rule(spec.nodal, "VelocityX").tolerance, ToleranceType::Relative, 1.0e-3,
                   1.0e-14);
  expect_tolerance(rule(spec.nodal, "DisplacementX").tolerance, ToleranceType::Absolute, 1.0e-9,
                   1.0e-10);
  expect_tolerance(rule(spec.nodal, "DisplacementY").tolerance, ToleranceType::Absolute, 2.0e-9,
                   0.0);
  EXPECT_EQ(spec.nodal.excluded, std::vector<std::string>{"VelocityY"});

  EXPECT_FALSE(spec.element.compare_all);
  EXPECT_EQ(rule(spec.element, "Damage").tolerance.type, ToleranceType::Ignore);
  expect_tolerance(rule(spec.element, "Dilatation").tolerance, ToleranceType::Combined, 1.0e-6,
                   1.0e-14);
}

TEST(CompFile, DefaultsFollowExodiff) {
  const ComparisonSpec spec = parse_text("COORDINATES\nTIME STEPS\nNODAL VARIABLES\n");
  expect_tolerance(spec.coordinates, ToleranceType::Absolute, 1.0e-6, 0.0);
  expect_tolerance(spec.time_steps, ToleranceType::Relative, 1.0e-6, 0.0);
  EXPECT_TRUE(spec.nodal.compare_all);
  EXPECT_TRUE(spec.element.empty());

  const ComparisonSpec everything = compare_everything();
  EXPECT_TRUE(everything.global.compare_all && everything.nodal.compare_all &&
              everything.element.compare_all);
  expect_tolerance(everything.nodal.default_tolerance, ToleranceType::Relative, 1.0e-6, 0.0);
}

TEST(CompFile, AppliesADefaultToleranceOnlyToLinesAfterIt) {
  // Pals_Simple_Shear.comp's order: COORDINATES comes before "default tolerance".
  const ComparisonSpec spec = parse_text(
      "COORDINATES absolute 1.e-9    # min separation not calculated\n"
      "default tolerance absolute 1.0e-9\n"
      "NODAL VARIABLES relative 1.e-6 floor 0.0\n"
      "\tDisplacementX  # min: 0 @ t1,n1\tmax: 9.28e-07 @ t4,n154\n"
      "\tForceY         relative 1.e-3 floor 0.0\n"
      "ELEMENT VARIABLES\n"
      "\tEquivalent_Plastic_Strain 1.0E-12\n");
  expect_tolerance(spec.coordinates, ToleranceType::Absolute, 1.0e-9, 0.0);
  expect_tolerance(spec.time_steps, ToleranceType::Relative, 1.0e-6, 0.0);  // no TIME STEPS line
  expect_tolerance(rule(spec.nodal, "DisplacementX").tolerance, ToleranceType::Relative, 1.0e-6,
                   0.0);
  expect_tolerance(rule(spec.nodal, "ForceY").tolerance, ToleranceType::Relative, 1.0e-3, 0.0);
  // A bare number keeps the section's type (here the default's, absolute).
  expect_tolerance(rule(spec.element, "Equivalent_Plastic_Strain").tolerance,
                   ToleranceType::Absolute, 1.0e-12, 0.0);
}

TEST(CompFile, KeywordsAreCaseInsensitive) {
  const ComparisonSpec spec = parse_text("Nodal Variables RELATIVE 1e-3 FLOOR 1e-9\n\tA\n");
  expect_tolerance(rule(spec.nodal, "A").tolerance, ToleranceType::Relative, 1.0e-3, 1.0e-9);
}

TEST(CompFile, RejectsWhatItCannotRead) {
  const char* const bad_files[] = {
      "NODAL VARIABLES absolute\n",              // type without a value
      "DEFAULT TOLERANCE\n",                     // no value at all
      "\tDisplacementX\n",                       // a name under no VARIABLES line
      "COORDINATES absolute 1e-6\n\tX\n",        // ... or under a line that is not one
      "NODESET VARIABLES\n",                     // exodiff has it; kerf-diff does not compare sets
      "FOO BAR\n",                               // unknown
      "NODAL VARIABLES\n\tA floor\n",            // floor without a value
      "NODAL VARIABLES\n\tA absolute -1\n",      // negative tolerance
      "NODAL VARIABLES\n\tA absolute 1e-6 x\n",  // trailing junk
      "NODAL VARIABLES\n\tA\n\ta\n",             // listed twice (names are case-insensitive)
      "NODAL VARIABLES\n\tA\n\t!B\n",            // include and exclude without (all)
  };
  for (const char* text : bad_files) {
    SCOPED_TRACE(text);
    EXPECT_THROW(parse_text(text), CompFileError);
  }
}

TEST(CompFile, ErrorsNameTheLine) {
  try {
    parse_text("DEFAULT TOLERANCE absolute 1e-9\n\nNODAL VARIABLES\n\tA relative\n");
    FAIL() << "expected a CompFileError";
  } catch (const CompFileError& error) {
    EXPECT_NE(std::string(error.what()).find("test.comp:4:"), std::string::npos) << error.what();
  }
  EXPECT_THROW(parse_comp_file("/nonexistent/case.comp"), CompFileError);
}

}  // namespace
}  // namespace kerf::diff
