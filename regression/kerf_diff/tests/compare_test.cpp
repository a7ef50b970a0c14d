// The comparison engine on small files written here, read back through the reader.
#include "compare.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

#include "test_files.hpp"

#if __has_include(<netcdf.h>)
#include <netcdf.h>
#define KERF_DIFF_HAVE_NETCDF_H 1
#endif

namespace kerf::diff {
namespace {

using test_files::element_index;
using test_files::make_model;
using test_files::model_value;
using test_files::node_index;
using test_files::variable;

ComparisonSpec spec_from(const std::string& text) {
  std::istringstream in(text);
  return parse_comp(in, "test.comp");
}

const QuantityResult& quantity(const ComparisonResult& result, const std::string& name) {
  for (const QuantityResult& q : result.quantities) {
    if (q.name == name) return q;
  }
  throw std::runtime_error("not compared: " + name);
}

bool mentions(const std::vector<std::string>& messages, const std::string& text) {
  return std::any_of(messages.begin(), messages.end(),
                     [&](const std::string& m) { return m.find(text) != std::string::npos; });
}

class CompareFiles : public ::testing::Test {
 protected:
  // Writes both models, reads them back and compares them.
  ComparisonResult compare_models(const ExodusData& model1, const ExodusData& model2,
                                  const ComparisonSpec& spec) {
    test_files::write_exodus(scratch_.file("1.e"), model1);
    test_files::write_exodus(scratch_.file("2.e"), model2);
    return compare(read_exodus(scratch_.file("1.e")), read_exodus(scratch_.file("2.e")), spec);
  }

  test_files::ScratchDir scratch_;
};

TEST_F(CompareFiles, IdenticalFilesMatch) {
  const ExodusData model = make_model({1, 2, 3, 4, 5}, 3);
  const ComparisonResult result = compare_models(model, model, compare_everything());
  EXPECT_EQ(result.exit_code(), exit_status::match);
  EXPECT_TRUE(result.problems.empty());
  // X, Y, Z, time, 1 global, 4 nodal, 2 element variables.
  EXPECT_EQ(result.quantities.size(), 11u);
  EXPECT_EQ(quantity(result, "DisplacementZ").compared, 15u);  // 5 nodes x 3 steps
  EXPECT_EQ(quantity(result, "Global_Kinetic_Energy").compared, 3u);
  EXPECT_EQ(quantity(result, "time values").compared, 3u);
  EXPECT_EQ(quantity(result, "X").compared, 5u);
  for (const QuantityResult& q : result.quantities) EXPECT_EQ(q.failures, 0u) << q.name;
}

TEST_F(CompareFiles, FindsOneNodalValueOffAtStep2Id3) {
  const ExodusData model1 = make_model({1, 2, 3, 4, 5}, 3);
  ExodusData model2 = model1;
  variable(model2.nodal, "DisplacementY").values[1][node_index(model2, 3)] += 1.0e-6;
  const ComparisonResult result = compare_models(
      model1, model2, spec_from("NODAL VARIABLES absolute 1e-9\n\tDisplacementY\n\tVelocityX\n"));

  EXPECT_EQ(result.exit_code(), exit_status::differ);
  const QuantityResult& off = quantity(result, "DisplacementY");
  EXPECT_EQ(off.failures, 1u);
  EXPECT_EQ(off.compared, 15u);
  EXPECT_NEAR(off.worst_delta, 1.0e-6, 1.0e-12);
  EXPECT_EQ(off.worst_step, 2);
  EXPECT_EQ(off.worst_id, 3);
  EXPECT_DOUBLE_EQ(off.worst_value1, model_value("DisplacementY", 1, 3));
  EXPECT_DOUBLE_EQ(off.worst_value2, model_value("DisplacementY", 1, 3) + 1.0e-6);
  EXPECT_EQ(quantity(result, "VelocityX").failures, 0u);
  EXPECT_EQ(result.failing_quantities(), 1u);
  // Only listed variables are compared (plus coordinates and time).
  EXPECT_EQ(result.quantities.size(), 6u);
}

TEST_F(CompareFiles, MatchesNodesByIdNotPosition) {
  const ExodusData model1 = make_model({1, 2, 3, 4, 5}, 2);
  ExodusData model2 = make_model({4, 2, 5, 1, 3}, 2);  // as another rank count would write it
  EXPECT_EQ(compare_models(model1, model2, compare_everything()).exit_code(), exit_status::match);

  variable(model2.nodal, "VelocityX").values[0][node_index(model2, 5)] = 7.0;
  const ComparisonResult result = compare_models(model1, model2, compare_everything());
  const QuantityResult& off = quantity(result, "VelocityX");
  EXPECT_EQ(off.failures, 1u);
  EXPECT_EQ(off.worst_id, 5);
  EXPECT_EQ(off.worst_step, 1);
  EXPECT_DOUBLE_EQ(off.worst_value2, 7.0);
}

TEST_F(CompareFiles, MatchesElementsByIdAcrossBlockLayouts) {
  const ExodusData model1 = make_model({1, 2, 3, 4, 5, 6}, 3);
  // Same ids, reversed and split over two blocks.
  ExodusData model2 = make_model({1, 2, 3, 4, 5, 6}, 3, {{6, 4, 2}, {5, 3, 1}});
  const std::string comp = "ELEMENT VARIABLES absolute 1e-12\n\tDilatation\n\tWeighted_Volume\n";
  const ComparisonResult same = compare_models(model1, model2, spec_from(comp));
  EXPECT_EQ(same.exit_code(), exit_status::match);
  EXPECT_EQ(quantity(same, "Dilatation").compared, 18u);

  variable(model2.element, "Dilatation").values[2][element_index(model2, 4)] += 0.5;
  const ComparisonResult result = compare_models(model1, model2, spec_from(comp));
  EXPECT_EQ(result.exit_code(), exit_status::differ);
  const QuantityResult& off = quantity(result, "Dilatation");
  EXPECT_EQ(off.failures, 1u);
  EXPECT_EQ(off.worst_id, 4);
  EXPECT_EQ(off.worst_step, 3);
  EXPECT_NEAR(off.worst_delta, 0.5, 1.0e-12);
}

TEST_F(CompareFiles, FindsAGlobalVariableDifference) {
  const ExodusData model1 = make_model({1, 2}, 4);
  ExodusData model2 = model1;
  variable(model2.global, "Global_Kinetic_Energy").values[2][0] *= 1.0 + 1.0e-3;
  const ComparisonResult result = compare_models(
      model1, model2, spec_from("GLOBAL VARIABLES relative 1e-6\n\tGlobal_Kinetic_Energy\n"));
  EXPECT_EQ(result.exit_code(), exit_status::differ);
  const QuantityResult& off = quantity(result, "Global_Kinetic_Energy");
  EXPECT_EQ(off.kind, Quantity::Global);
  EXPECT_EQ(off.failures, 1u);
  EXPECT_EQ(off.worst_step, 3);
  EXPECT_EQ(off.worst_id, 0);
  EXPECT_NEAR(off.worst_delta, 1.0e-3 / (1.0 + 1.0e-3), 1.0e-12);
}

TEST_F(CompareFiles, AListedVariableMissingFromAFileIsAnError) {
  const ExodusData model1 = make_model({1, 2, 3}, 2);
  ExodusData model2 = model1;
  model2.nodal.erase(model2.nodal.begin() + 3);  // VelocityX
  const ComparisonResult result = compare_models(
      model1, model2, spec_from("NODAL VARIABLES absolute 1e-9\n\tVelocityX\n\tDisplacementX\n"));
  EXPECT_EQ(result.exit_code(), exit_status::error);
  EXPECT_TRUE(mentions(result.problems, "\"VelocityX\" is not in FILE2"));
  EXPECT_EQ(quantity(result, "DisplacementX").compared, 6u);  // the rest is still compared

  // Comparing everything, a variable only one file has is worth a note, not an error.
  const ComparisonResult all = compare_models(model1, model2, compare_everything());
  EXPECT_EQ(all.exit_code(), exit_status::match);
  EXPECT_TRUE(mentions(all.notes, "\"VelocityX\" is only in FILE1"));
}

TEST_F(CompareFiles, DifferentStepCountsAreAnError) {
  const ComparisonResult result =
      compare_models(make_model({1, 2}, 3), make_model({1, 2}, 4), compare_everything());
  EXPECT_EQ(result.exit_code(), exit_status::error);
  EXPECT_TRUE(mentions(result.problems, "FILE1 has 3 time steps, FILE2 has 4"));
  EXPECT_EQ(quantity(result, "time values").compared, 3u);  // the common steps still compared
}

TEST_F(CompareFiles, DifferentEntitiesAreAnError) {
  const ComparisonResult fewer =
      compare_models(make_model({1, 2, 3}, 1), make_model({1, 2}, 1), compare_everything());
  EXPECT_EQ(fewer.exit_code(), exit_status::error);
  EXPECT_TRUE(mentions(fewer.problems, "FILE1 has 3 nodes, FILE2 has 2"));
  EXPECT_TRUE(mentions(fewer.problems, "FILE1 has 3 elements, FILE2 has 2"));

  const ComparisonResult other_ids =
      compare_models(make_model({1, 2, 3}, 1), make_model({1, 2, 7}, 1), compare_everything());
  EXPECT_EQ(other_ids.exit_code(), exit_status::error);
  EXPECT_TRUE(
      mentions(other_ids.problems, "node id 3 of FILE1 is not in FILE2 (1 such ids in all)"));
}

TEST_F(CompareFiles, AVariableOnDifferentElementsIsAnError) {
  const ExodusData model1 = make_model({1, 2, 3, 4}, 2);
  ExodusData model2 = make_model({1, 2, 3, 4}, 2, {{1, 2}, {3, 4}});
  Variable& dilatation = variable(model2.element, "Dilatation");
  dilatation.defined = {true, true, false, false};  // not on block 2
  const ComparisonResult result = compare_models(model1, model2, compare_everything());
  EXPECT_EQ(result.exit_code(), exit_status::error);
  EXPECT_TRUE(
      mentions(result.problems, "\"Dilatation\" is defined on 2 elements in one file only"));
  EXPECT_EQ(quantity(result, "Dilatation").compared, 4u);  // elements 1, 2 at 2 steps
}

TEST_F(CompareFiles, FloorIgnoresTinyValues) {
  ExodusData model1 = make_model({1, 2}, 1);
  ExodusData model2 = model1;
  variable(model1.nodal, "DisplacementZ").values[0] = {1.0e-14, 1.0};
  variable(model2.nodal, "DisplacementZ").values[0] = {-3.0e-14, 1.0};
  EXPECT_EQ(
      compare_models(model1, model2,
                     spec_from("NODAL VARIABLES relative 1e-6 floor 1e-12\n\tDisplacementZ\n"))
          .exit_code(),
      exit_status::match);
  EXPECT_EQ(
      compare_models(model1, model2, spec_from("NODAL VARIABLES relative 1e-6\n\tDisplacementZ\n"))
          .exit_code(),
      exit_status::differ);
}

TEST_F(CompareFiles, ListedNamesAreCaseInsensitiveAndVectorsExpand) {
  const ExodusData model = make_model({1, 2}, 1);
  const ComparisonResult result = compare_models(
      model, model, spec_from("NODAL VARIABLES absolute 1e-9\n\tdisplacement\n\tvelocityx\n"));
  EXPECT_EQ(result.exit_code(), exit_status::match);
  for (const char* name : {"DisplacementX", "DisplacementY", "DisplacementZ", "VelocityX"}) {
    EXPECT_EQ(quantity(result, name).compared, 2u) << name;
  }
}

TEST_F(CompareFiles, ExcludedVariablesAreSkipped) {
  const ExodusData model = make_model({1, 2}, 1);
  const ComparisonResult result =
      compare_models(model, model, spec_from("NODAL VARIABLES\n\t!VelocityX\n"));
  EXPECT_EQ(result.exit_code(), exit_status::match);
  EXPECT_THROW(quantity(result, "VelocityX"), std::runtime_error);
  EXPECT_NO_THROW(quantity(result, "DisplacementX"));
}

TEST_F(CompareFiles, ReaderRoundTripsWhatWasWritten) {
  const ExodusData model = make_model({10, 20, 30}, 2, {{30}, {10, 20}});
  test_files::write_exodus(scratch_.file("m.e"), model);
  const ExodusData read = read_exodus(scratch_.file("m.e"));
  EXPECT_EQ(read.node_ids, model.node_ids);
  EXPECT_EQ(read.element_ids, model.element_ids);
  ASSERT_EQ(read.blocks.size(), 2u);
  EXPECT_EQ(read.blocks[0].topology, "SPHERE");
  EXPECT_EQ(read.times, model.times);
  EXPECT_EQ(read.coordinates, model.coordinates);
  ASSERT_EQ(read.nodal.size(), model.nodal.size());
  EXPECT_EQ(read.nodal[2].name, "DisplacementZ");
  EXPECT_EQ(read.nodal[2].values, model.nodal[2].values);
  EXPECT_EQ(read.element[1].values, model.element[1].values);
  EXPECT_EQ(read.global[0].values, model.global[0].values);
}

TEST_F(CompareFiles, UnreadableFilesThrow) {
  EXPECT_THROW(read_exodus(scratch_.file("missing.e")), ExodusError);
  EXPECT_THROW(read_exodus(scratch_.write_text("text.e", "not exodus\n")), ExodusError);
}

#ifdef KERF_DIFF_HAVE_NETCDF_H
// Peridigm's files can carry garbage after a name's terminating NUL; it is not part of the name.
TEST_F(CompareFiles, NamesAreCutAtTheFirstNul) {
  const std::string path = scratch_.file("garbage.e");
  test_files::write_exodus(path, make_model({1, 2}, 1));
  int nc = 0;
  ASSERT_EQ(nc_open(path.c_str(), NC_WRITE, &nc), NC_NOERR);
  int names_var = 0;
  ASSERT_EQ(nc_inq_varid(nc, "name_nod_var", &names_var), NC_NOERR);
  const char raw[] = "DisplacementX\0?\372garbage";
  const size_t start[2] = {0, 0};
  const size_t count[2] = {1, sizeof raw - 1};
  ASSERT_EQ(nc_put_vara_text(nc, names_var, start, count, raw), NC_NOERR);
  ASSERT_EQ(nc_close(nc), NC_NOERR);
  EXPECT_EQ(read_exodus(path).nodal[0].name, "DisplacementX");
}
#endif

}  // namespace
}  // namespace kerf::diff
