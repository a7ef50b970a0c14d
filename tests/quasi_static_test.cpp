// End to end: the QuasiStatic solver's load steps, its Nonlinear_Solver_Iterations output, and a
// run that cannot converge: it halves the failing step as often as allowed, then stops with exit
// code 3, the residual history in the message, and the outputs holding the last converged step.
#include "exodus_reader.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

using kerf_test::replace_once;
using kerf_test::run_kerf;
using kerf_test::TempDir;

namespace {

// A 4 x 2 x 2 steel bar (ids x fastest: the x = min face is 1 5 9 13, the x = max face 4 8 12 16),
// clamped at one end; the other end is pulled by 1 mm from t = 1.5 on (nothing moves before).
// Three load steps at 0, 1, 2.
const char* kDeck = R"(<ParameterList>
  <ParameterList name="Discretization">
    <Parameter name="Type" type="string" value="PdQuickGrid"/>
    <ParameterList name="TensorProduct3DMeshGenerator">
      <Parameter name="Type" type="string" value="PdQuickGrid"/>
      <Parameter name="X Origin" type="double" value="0.0"/>
      <Parameter name="Y Origin" type="double" value="0.0"/>
      <Parameter name="Z Origin" type="double" value="0.0"/>
      <Parameter name="X Length" type="double" value="0.04"/>
      <Parameter name="Y Length" type="double" value="0.02"/>
      <Parameter name="Z Length" type="double" value="0.02"/>
      <Parameter name="Number Points X" type="int" value="4"/>
      <Parameter name="Number Points Y" type="int" value="2"/>
      <Parameter name="Number Points Z" type="int" value="2"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Materials">
    <ParameterList name="steel">
      <Parameter name="Material Model" type="string" value="Elastic"/>
      <Parameter name="Density" type="double" value="7800.0"/>
      <Parameter name="Bulk Modulus" type="double" value="130.0e9"/>
      <Parameter name="Shear Modulus" type="double" value="78.0e9"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Blocks">
    <ParameterList name="all">
      <Parameter name="Block Names" type="string" value="block_1"/>
      <Parameter name="Material" type="string" value="steel"/>
      <Parameter name="Horizon" type="double" value="0.0151"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Boundary Conditions">
    <Parameter name="Left Node Set" type="string" value="1 5 9 13"/>
    <Parameter name="Right Node Set" type="string" value="4 8 12 16"/>
    <ParameterList name="Clamp x">
      <Parameter name="Type" type="string" value="Prescribed Displacement"/>
      <Parameter name="Node Set" type="string" value="Left Node Set"/>
      <Parameter name="Coordinate" type="string" value="x"/>
      <Parameter name="Value" type="string" value="0.0"/>
    </ParameterList>
    <ParameterList name="Clamp y">
      <Parameter name="Type" type="string" value="Prescribed Displacement"/>
      <Parameter name="Node Set" type="string" value="Left Node Set"/>
      <Parameter name="Coordinate" type="string" value="y"/>
      <Parameter name="Value" type="string" value="0.0"/>
    </ParameterList>
    <ParameterList name="Clamp z">
      <Parameter name="Type" type="string" value="Prescribed Displacement"/>
      <Parameter name="Node Set" type="string" value="Left Node Set"/>
      <Parameter name="Coordinate" type="string" value="z"/>
      <Parameter name="Value" type="string" value="0.0"/>
    </ParameterList>
    <ParameterList name="Pull">
      <Parameter name="Type" type="string" value="Prescribed Displacement"/>
      <Parameter name="Node Set" type="string" value="Right Node Set"/>
      <Parameter name="Coordinate" type="string" value="x"/>
      <Parameter name="Value" type="string" value="if(t&lt;1.5){value=0.0;} else{value=0.001;}"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Solver">
    <Parameter name="Initial Time" type="double" value="0.0"/>
    <Parameter name="Final Time" type="double" value="2.0"/>
    <ParameterList name="QuasiStatic">
      <Parameter name="Time Steps" type="string" value="0 1 2"/>
      <Parameter name="Absolute Tolerance" type="double" value="TOLERANCE"/>
      <Parameter name="Maximum Solver Iterations" type="int" value="3"/>
      <ParameterList name="Adaptive Load-Stepping">
        <Parameter name="Maximum load step reductions in one step" type="int" value="2"/>
        <Parameter name="Maximum total load step reductions" type="int" value="2"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Output Filename" type="string" value="bar"/>
    <ParameterList name="Output Variables">
      <Parameter name="Displacement" type="bool" value="true"/>
      <Parameter name="Nonlinear_Solver_Iterations" type="bool" value="true"/>
    </ParameterList>
  </ParameterList>
</ParameterList>
)";

// A variable's values at every record, by name, from the comparator's reader (empty if absent).
std::vector<std::vector<double>> series(const std::vector<kerf::diff::Variable>& vars, const std::string& name) {
  for (const auto& v : vars)
    if (v.name == name) return v.values;
  return {};
}

// kDeck (or a variant) with its material's model line replaced by these lines.
std::string with_material(const std::string& deck, const std::string& lines) {
  return replace_once(deck, R"(<Parameter name="Material Model" type="string" value="Elastic"/>)", lines);
}

// kDeck (or a variant) writing these output variables too.
std::string with_outputs(const std::string& deck, const std::vector<std::string>& names) {
  std::string lines = R"(<Parameter name="Nonlinear_Solver_Iterations" type="bool" value="true"/>)";
  for (const auto& n : names) lines += "\n      <Parameter name=\"" + n + "\" type=\"bool\" value=\"true\"/>";
  return replace_once(deck, R"(<Parameter name="Nonlinear_Solver_Iterations" type="bool" value="true"/>)", lines);
}

struct Records {
  std::vector<double> times, iterations;  // per record: time, Nonlinear_Solver_Iterations
  std::vector<double> last_displacement_x;  // DisplacementX of the last record
};

// Read with the comparator's reader; a missing or unreadable file gives empty records.
Records read_records(const std::string& file) {
  Records r;
  try {
    const kerf::diff::ExodusData d = kerf::diff::read_exodus(file);
    r.times = d.times;
    for (const auto& record : series(d.global, "Nonlinear_Solver_Iterations")) r.iterations.push_back(record.at(0));
    const auto ux = series(d.nodal, "DisplacementX");
    if (!ux.empty()) r.last_displacement_x = ux.back();
  } catch (const kerf::diff::ExodusError&) {
  }
  return r;
}

TEST(QuasiStatic, ConvergesAndCountsNewtonIterations) {
  TempDir dir;
  kerf_test::write_file(dir.file("bar.xml"), replace_once(kDeck, "TOLERANCE", "1.0e-3"));
  const auto r = run_kerf({"bar.xml"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("QuasiStatic: load step 2, t = 2:"), std::string::npos) << r.err;
  const Records rec = read_records(dir.file("bar.e"));
  ASSERT_EQ(rec.times, (std::vector<double>{0.0, 1.0, 2.0}));
  ASSERT_EQ(rec.iterations.size(), 3u);
  EXPECT_EQ(rec.iterations[1], 0.0);  // nothing moves up to t = 1: the residual is exactly zero
  EXPECT_GT(rec.iterations[2], 0.0);
}

std::vector<double> global_series(const std::string& file, const std::string& name) {
  std::vector<double> out;
  for (const auto& record : series(kerf::diff::read_exodus(file).global, name)) out.push_back(record.at(0));
  return out;
}

// Per load step, the linear iterations and the residual are Exodus globals too, the same numbers
// as the log's line for the step.
TEST(QuasiStatic, LinearIterationsAndResidualAreGlobalOutputs) {
  TempDir dir;
  std::string deck = replace_once(kDeck, "TOLERANCE", "1.0e-3");
  deck = with_outputs(deck, {"Linear_Solver_Iterations", "Residual_Norm", "Residual_Tolerance"});
  kerf_test::write_file(dir.file("bar.xml"), deck);
  const auto r = run_kerf({"bar.xml"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string key = "QuasiStatic: load step 2, t = 2: ";
  const size_t at = r.err.find(key);
  ASSERT_NE(at, std::string::npos) << r.err;
  int newton = -1, linear = -1;
  double residual = -1, tolerance = -1;
  ASSERT_EQ(std::sscanf(r.err.c_str() + at + key.size(), "%d Newton iterations, %d linear iterations, residual %lf (tolerance %lf)",
                        &newton, &linear, &residual, &tolerance),
            4)
      << r.err;
  const std::string file = dir.file("bar.e");
  const auto linear_out = global_series(file, "Linear_Solver_Iterations");
  const auto residual_out = global_series(file, "Residual_Norm");
  const auto tolerance_out = global_series(file, "Residual_Tolerance");
  ASSERT_EQ(linear_out.size(), 3u);
  ASSERT_EQ(residual_out.size(), 3u);
  ASSERT_EQ(tolerance_out.size(), 3u);
  EXPECT_EQ(linear_out[1], 0.0);  // nothing moves up to t = 1
  EXPECT_EQ(residual_out[1], 0.0);
  EXPECT_GT(linear, 0);
  EXPECT_EQ(linear_out[2], static_cast<double>(linear));
  EXPECT_NEAR(residual_out[2], residual, 1e-5 * residual);  // the log prints 6 digits
  EXPECT_GT(residual_out[2], 0.0);
  EXPECT_LE(residual_out[2], 1.0e-3);
  EXPECT_EQ(tolerance_out[2], 1.0e-3);
}

TEST(QuasiStatic, AStepThatCannotConvergeStopsWithTheLastConvergedStepKept) {
  TempDir dir;
  // No residual of a loaded step reaches 1e-30 N: the step 1 -> 2 fails and is halved twice (to
  // 1.5, where the load is already on, then to 1.25, where it is not, which converges); the step
  // 1.25 -> 1.5 fails too, a third halving exceeds the total of 2, and the run stops.
  kerf_test::write_file(dir.file("bar.xml"), replace_once(kDeck, "TOLERANCE", "1.0e-30"));
  const auto r = run_kerf({"bar.xml"}, dir.path());
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("did not converge"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("residual (|r|_2 + 20 |r|_inf) per Newton iteration"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("The outputs hold the last converged load step (time 1.25)"), std::string::npos) << r.err;
  const Records rec = read_records(dir.file("bar.e"));
  EXPECT_EQ(rec.times, (std::vector<double>{0.0, 1.0, 1.25}));
}

// The assembled stiffness (with ILU(0), Jacobi or MueLu through Stratimikos), the matrix-free one
// (with block Jacobi or MueLu on its bond springs) and finite differences of the force give the
// same answer.
TEST(QuasiStatic, AssembledMatrixFreeAndFiniteDifferenceTangentsAgree) {
  std::vector<std::vector<double>> results;
  for (const char* choice : {"", "Assembled|RILUK", "Assembled|Jacobi", "Finite Difference|Jacobi", "Assembled|MueLu",
                             "Matrix-Free|MueLu"}) {
    TempDir dir;
    std::string deck = replace_once(kDeck, "TOLERANCE", "1.0e-3");
    const std::string c = choice;
    if (!c.empty())
      deck = replace_once(deck, "<ParameterList name=\"Adaptive Load-Stepping\">",
                          "<Parameter name=\"Kerf Tangent\" type=\"string\" value=\"" + c.substr(0, c.find('|')) +
                              "\"/><Parameter name=\"Kerf Preconditioner\" type=\"string\" value=\"" +
                              c.substr(c.find('|') + 1) + "\"/><ParameterList name=\"Adaptive Load-Stepping\">");
    kerf_test::write_file(dir.file("bar.xml"), deck);
    const auto r = run_kerf({"bar.xml", "--quiet"}, dir.path());
    ASSERT_EQ(r.exit_code, 0) << choice << ": " << r.err;
    results.push_back(read_records(dir.file("bar.e")).last_displacement_x);
    ASSERT_EQ(results.back().size(), 16u);
  }
  for (size_t k = 1; k < results.size(); ++k)
    for (size_t i = 0; i < 16; ++i) EXPECT_NEAR(results[k][i], results[0][i], 1e-12) << "variant " << k << " point " << i;
  EXPECT_NEAR(results[0][3], 0.001, 1e-15);  // the pulled end
}

// Peridigm's "Switch to Verlet": past the halving limits the run goes on explicitly from the last
// converged load step to the final time instead of stopping.
TEST(QuasiStatic, SwitchToVerletGoesOnFromTheLastConvergedStep) {
  TempDir dir;
  std::string deck = replace_once(kDeck, "TOLERANCE", "1.0e-30");
  deck = replace_once(deck, "value=\"0 1 2\"", "value=\"0 1.0e-5 2.0e-5\"");
  deck = replace_once(deck, "value=\"2.0\"", "value=\"2.0e-5\"");
  deck = replace_once(deck, "if(t&lt;1.5){value=0.0;} else{value=0.001;}", "if(t&lt;1.5e-5){value=0.0;} else{value=1.0e-6;}");
  deck = replace_once(deck, "<Parameter name=\"Maximum total load step reductions\" type=\"int\" value=\"2\"/>",
                      "<Parameter name=\"Maximum total load step reductions\" type=\"int\" value=\"2\"/>"
                      "<ParameterList name=\"Switch to Verlet\"><Parameter name=\"Safety Factor\" type=\"double\" value=\"0.5\"/></ParameterList>");
  kerf_test::write_file(dir.file("bar.xml"), deck);
  const auto r = run_kerf({"bar.xml"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("switching to Verlet from t = 1.25e-05"), std::string::npos) << r.err;
  const Records rec = read_records(dir.file("bar.e"));
  ASSERT_GT(rec.times.size(), 4u);
  EXPECT_DOUBLE_EQ(rec.times[1], 1.0e-5);
  EXPECT_DOUBLE_EQ(rec.times[2], 1.25e-5);
  for (size_t k = 1; k < rec.times.size(); ++k) EXPECT_GT(rec.times[k], rec.times[k - 1]);
  EXPECT_LE(rec.times.back(), 2.0e-5);
  EXPECT_GT(rec.times.back(), 1.9e-5);
}

// Bad QuasiStatic lists stop before anything runs (exit 2), naming the deck path.
#define kIterations "<Parameter name=\"Maximum Solver Iterations\" type=\"int\" value=\"3\"/>"
#define kAssembledThen kIterations "<Parameter name=\"Kerf Tangent\" type=\"string\" value=\"Assembled\"/>"
TEST(QuasiStatic, BadListsAreDeckErrors) {
  const std::string ok = replace_once(kDeck, "TOLERANCE", "1.0e-3");
  const struct {
    const char *from, *to, *expect;
  } cases[] = {
      {"<Parameter name=\"Time Steps\" type=\"string\" value=\"0 1 2\"/>",
       "<Parameter name=\"Time Steps\" type=\"string\" value=\"0 1 x\"/>",
       "Solver/QuasiStatic/Time Steps: 'x' is not a number"},
      {"<Parameter name=\"Time Steps\" type=\"string\" value=\"0 1 2\"/>",
       "<Parameter name=\"Time Steps\" type=\"string\" value=\"0 1 2\"/><Parameter name=\"Number of Load Steps\" type=\"int\" value=\"2\"/>",
       "Solver/QuasiStatic: give exactly one of 'Number of Load Steps' and 'Time Steps'"},
      {"<Parameter name=\"Maximum Solver Iterations\"", "<Parameter name=\"Maximum Solver Iteration\"",
       "did you mean 'Maximum Solver Iterations'"},
      {"<Parameter name=\"Maximum Solver Iterations\" type=\"int\" value=\"3\"/>",
       "<Parameter name=\"Maximum Solver Iterations\" type=\"int\" value=\"3\"/><Parameter name=\"Kerf Preconditioner\" type=\"string\" value=\"RILUK\"/>",
       "Solver/QuasiStatic/Kerf Preconditioner: RILUK needs the assembled tangent"},
      {kIterations,
       kIterations "<Parameter name=\"Kerf Preconditioner\" type=\"string\" value=\"MueLu\"/>"
                   "<Parameter name=\"Kerf Tangent\" type=\"string\" value=\"Finite Difference\"/>",
       "Solver/QuasiStatic/Kerf Preconditioner: MueLu needs the analytic tangent"},
      {kIterations, kIterations "<ParameterList name=\"Stratimikos\"/>",
       "Solver/QuasiStatic/Stratimikos: a Stratimikos list needs the assembled tangent"},
      {kIterations, kAssembledThen "<Parameter name=\"Kerf Preconditioner\" type=\"string\" value=\"RILUK\"/><ParameterList name=\"Stratimikos\"/>",
       "Solver/QuasiStatic/Stratimikos: the list chooses the method and the preconditioner: leave out 'Belos Linear Solver' and 'Kerf Preconditioner'"},
      {kIterations, kAssembledThen "<ParameterList name=\"Stratimikos\"><Parameter name=\"Preconditioner Typ\" type=\"string\" value=\"MueLu\"/></ParameterList>",
       "Solver/QuasiStatic/Stratimikos/Preconditioner Typ: unknown parameter for Stratimikos (did you mean 'Preconditioner Type'?)"},
      {kIterations, kAssembledThen "<ParameterList name=\"Stratimikos\"><Parameter name=\"Preconditioner Type\" type=\"string\" value=\"MeuLu\"/></ParameterList>",
       "Solver/QuasiStatic/Stratimikos/Preconditioner Type: value 'MeuLu' is not one of"},
      {kIterations, kAssembledThen "<ParameterList name=\"Stratimikos\"><ParameterList name=\"Linear Solver Types\"><ParameterList name=\"AztecOO\"/></ParameterList></ParameterList>",
       "not supported: Solver/QuasiStatic/Stratimikos/Linear Solver Types/AztecOO = (list) (Kerf's matrices are Tpetra's: AztecOO runs as Belos"},
      {kIterations, kAssembledThen "<ParameterList name=\"Stratimikos\"><ParameterList name=\"Linear Solver Types\"><ParameterList name=\"Belos\"><ParameterList name=\"Solver Types\"><ParameterList name=\"Pseudo Block GMRES\"><Parameter name=\"Maximum Iteration\" type=\"int\" value=\"5\"/></ParameterList></ParameterList></ParameterList></ParameterList></ParameterList>",
       "Solver/QuasiStatic/Stratimikos: Stratimikos does not accept this list: Error, the parameter {name=\"Maximum Iteration\",type=\"int\",value=\"5\"} in the parameter (sub)list \"Pseudo Block GMRES\" was not found in the list of valid parameters! (did you mean 'Maximum Iterations'?)"},
      {kIterations, kAssembledThen "<ParameterList name=\"Stratimikos\"><ParameterList name=\"Preconditioner Types\"><ParameterList name=\"MueLu\"><Parameter name=\"coarse: max sise\" type=\"int\" value=\"100\"/></ParameterList></ParameterList></ParameterList>",
       "Solver/QuasiStatic/Stratimikos: Stratimikos does not accept this list: The parameter name \"coarse: max sise\" is not valid. Did you mean \"coarse: max size\"?"},
      {"<Parameter name=\"Maximum total load step reductions\" type=\"int\" value=\"2\"/>",
       "<Parameter name=\"Maximum total load step reductions\" type=\"int\" value=\"2\"/><Parameter name=\"Adaptive output frequency\" type=\"bool\" value=\"true\"/>",
       "Solver/QuasiStatic/Adaptive Load-Stepping/Adaptive output frequency: true needs a 'Switch to Verlet' list with an 'Output Frequency'"},
  };
  for (const auto& c : cases) {
    TempDir dir;
    kerf_test::write_file(dir.file("bar.xml"), replace_once(ok, c.from, c.to));
    const auto r = run_kerf({"bar.xml"}, dir.path());
    EXPECT_EQ(r.exit_code, 2) << c.expect << "\n" << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << r.err;
    EXPECT_FALSE(kerf_test::file_exists(dir.file("bar.e")));
  }
}

}  // namespace

// Initialize Predictor From Previous Solver: under a steady ramp, the second quasi-static list's
// first load step starts from the rate the first list ended with, and needs fewer Newton
// iterations than starting from rest.
TEST(QuasiStatic, PredictorFromThePreviousSolverList) {
  auto newton_in_second_list = [](bool predictor) {
    TempDir dir;
    std::string deck = replace_once(kDeck, "TOLERANCE", "1.0e-6");
    deck = replace_once(deck, "if(t&lt;1.5){value=0.0;} else{value=0.001;}", "0.0005*t");
    const std::string second = std::string(R"(  <ParameterList name="Solver 2">
    <Parameter name="Initial Time" type="double" value="2.0"/>
    <Parameter name="Final Time" type="double" value="3.0"/>
    <Parameter name="Initialize Predictor From Previous Solver" type="bool" value=")") +
                               (predictor ? "true" : "false") + R"("/>
    <ParameterList name="QuasiStatic">
      <Parameter name="Time Steps" type="string" value="2 3"/>
      <Parameter name="Absolute Tolerance" type="double" value="1.0e-6"/>
      <Parameter name="Maximum Solver Iterations" type="int" value="10"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Output">)";
    deck = replace_once(deck, "  <ParameterList name=\"Output\">", second);
    deck = replace_once(deck, "<Parameter name=\"Maximum Solver Iterations\" type=\"int\" value=\"3\"/>",
                        "<Parameter name=\"Maximum Solver Iterations\" type=\"int\" value=\"10\"/>");
    kerf_test::write_file(dir.file("bar.xml"), deck);
    const auto r = run_kerf({"bar.xml", "--quiet"}, dir.path());
    EXPECT_EQ(r.exit_code, 0) << r.err;
    const Records rec = read_records(dir.file("bar.e"));
    EXPECT_EQ(rec.times.size(), 4u);
    return rec.iterations.size() == 4 ? rec.iterations[3] - rec.iterations[2] : -1.0;
  };
  const double with = newton_in_second_list(true), without = newton_in_second_list(false);
  EXPECT_GE(with, 0.0);
  EXPECT_LT(with, without) << "Newton iterations of the second list's step: " << with << " with the predictor, "
                           << without << " without";
}

// The last record's values of an element variable, by name (empty if absent).
std::vector<double> last_element_variable(const std::string& file, const std::string& name) {
  const auto values = series(kerf::diff::read_exodus(file).element, name);
  return values.empty() ? std::vector<double>{} : values.back();
}

// A load step whose increment inverts points (det F <= 0) is halved: its state is inadmissible.
// Before, the correspondence material released those points for good, and a step whose every
// free point was released "converged" on forces that were simply gone.
TEST(QuasiStatic, ALoadStepThatInvertsPointsIsHalvedNotReleased) {
  TempDir dir;
  // The right face jumps by -35 mm at t = 1.5, past every other point: the steps 1 -> 2 and
  // 1 -> 1.5 invert the points next to it; 1 -> 1.25 (no load) converges; 1.25 -> 1.5 inverts them
  // again and a third halving exceeds the limit of 2.
  std::string deck = replace_once(kDeck, "TOLERANCE", "1.0e-6");  // above the round-off of F = I at rest
  deck = replace_once(deck, "else{value=0.001;}", "else{value=-0.035;}");
  deck = with_material(deck, R"(<Parameter name="Material Model" type="string" value="Elastic Correspondence"/>
      <Parameter name="Hourglass Coefficient" type="double" value="0.02"/>)");
  deck = with_outputs(deck, {"Correspondence_Released"});
  kerf_test::write_file(dir.file("bar.xml"), deck);
  const auto r = run_kerf({"bar.xml"}, dir.path());
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("load step to t = 2 not converged (its increment inverts 8 points (det F <= 0)); halving it"),
            std::string::npos) << r.err;
  EXPECT_NE(r.err.find("The outputs hold the last converged load step (time 1.25)"), std::string::npos) << r.err;
  const std::vector<double> released = last_element_variable(dir.file("bar.e"), "Correspondence_Released");
  ASSERT_EQ(released.size(), 16u);
  for (size_t i = 0; i < released.size(); ++i) EXPECT_EQ(released[i], 0.0) << "point " << i + 1;
}

// A load step that fails leaves nothing behind: what its attempts accumulated in fields carried
// in place (FieldSpec::history; here Johnson-Cook ductile damage from the trial states' plastic
// strain) is undone with the bond damage, so the run keeps the last converged state.
TEST(QuasiStatic, AFailedLoadStepLeavesNoDuctileDamage) {
  TempDir dir;
  // Pulled 1 mm (3 % strain, 20 times the yield strain) at t = 1.5 with one Newton iteration
  // allowed: the loaded attempts fail, 1 -> 1.25 (no load) converges, the run stops there.
  std::string deck = replace_once(kDeck, "TOLERANCE", "1.0e-6");
  deck = replace_once(deck, R"(<Parameter name="Maximum Solver Iterations" type="int" value="3"/>)",
                      R"(<Parameter name="Maximum Solver Iterations" type="int" value="1"/>)");
  deck = with_material(deck, R"(<Parameter name="Material Model" type="string" value="Elastic Plastic Correspondence"/>
      <Parameter name="Hourglass Coefficient" type="double" value="0.02"/>
      <Parameter name="Yield Stress" type="double" value="150.0e6"/>)");
  deck = replace_once(deck, R"(<Parameter name="Material" type="string" value="steel"/>)",
                      R"(<Parameter name="Material" type="string" value="steel"/>
      <Parameter name="Damage Model" type="string" value="ductile"/>)");
  deck = replace_once(deck, R"(  <ParameterList name="Boundary Conditions">)", R"(  <ParameterList name="Damage Models">
    <ParameterList name="ductile">
      <Parameter name="Damage Model" type="string" value="Johnson Cook"/>
      <Parameter name="D1" type="double" value="0.05"/>
      <Parameter name="D2" type="double" value="0.0"/>
      <Parameter name="D3" type="double" value="0.0"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Boundary Conditions">)");
  deck = with_outputs(deck, {"Ductile_Damage"});
  kerf_test::write_file(dir.file("bar.xml"), deck);
  const auto r = run_kerf({"bar.xml"}, dir.path());
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("The outputs hold the last converged load step (time 1.25)"), std::string::npos) << r.err;
  const std::vector<double> damage = last_element_variable(dir.file("bar.e"), "Ductile_Damage");
  ASSERT_EQ(damage.size(), 16u);
  for (size_t i = 0; i < damage.size(); ++i) EXPECT_EQ(damage[i], 0.0) << "point " << i + 1;
}
