// End to end: NOXQuasiStatic solves its load steps with NOX. Each NOX solver and direction Kerf
// offers reaches QuasiStatic's answer on a small bar (LPS, and PMB, whose tangent reads the
// positions, so the trust regions' restores matter), counts its iterations in
// Nonlinear_Solver_Iterations, and NOX's refusal of a bad list is a deck error.
#include "test_support.hpp"

#include <exodusII.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

using kerf_test::replace_once;
using kerf_test::run_kerf;
using kerf_test::TempDir;

namespace {

// A 6 x 2 x 2 bar (ids x fastest), clamped at x = min, the x = max face pulled by 0.1 mm in two
// load steps (with a transverse nudge, so that the answer is not a uniform stretch).
const char* kDeck = R"(<ParameterList>
  <ParameterList name="Discretization">
    <Parameter name="Type" type="string" value="PdQuickGrid"/>
    <ParameterList name="TensorProduct3DMeshGenerator">
      <Parameter name="Type" type="string" value="PdQuickGrid"/>
      <Parameter name="X Origin" type="double" value="0.0"/>
      <Parameter name="Y Origin" type="double" value="0.0"/>
      <Parameter name="Z Origin" type="double" value="0.0"/>
      <Parameter name="X Length" type="double" value="0.06"/>
      <Parameter name="Y Length" type="double" value="0.02"/>
      <Parameter name="Z Length" type="double" value="0.02"/>
      <Parameter name="Number Points X" type="int" value="6"/>
      <Parameter name="Number Points Y" type="int" value="2"/>
      <Parameter name="Number Points Z" type="int" value="2"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Materials">
    <ParameterList name="steel">
      <Parameter name="Material Model" type="string" value="MATERIAL"/>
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
    <Parameter name="Left Node Set" type="string" value="1 7 13 19"/>
    <Parameter name="Right Node Set" type="string" value="6 12 18 24"/>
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
      <Parameter name="Value" type="string" value="0.0001*t"/>
    </ParameterList>
    <ParameterList name="Nudge">
      <Parameter name="Type" type="string" value="Prescribed Displacement"/>
      <Parameter name="Node Set" type="string" value="Right Node Set"/>
      <Parameter name="Coordinate" type="string" value="y"/>
      <Parameter name="Value" type="string" value="0.00002*t"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Solver">
    <Parameter name="Initial Time" type="double" value="0.0"/>
    <Parameter name="Final Time" type="double" value="1.0"/>
    SOLVER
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

const char* kQuasiStatic = R"(<ParameterList name="QuasiStatic">
      <Parameter name="Number of Load Steps" type="int" value="2"/>
      <Parameter name="Relative Tolerance" type="double" value="1.0e-11"/>
    </ParameterList>)";

// A NOXQuasiStatic list: `solver`, and the Direction and Line Search lists' contents.
std::string nox(const std::string& solver, const std::string& direction, const std::string& line_search,
                const std::string& more = "") {
  return R"(<ParameterList name="NOXQuasiStatic">
      <Parameter name="Nonlinear Solver" type="string" value=")" + solver + R"("/>
      <Parameter name="Number of Load Steps" type="int" value="2"/>
      <Parameter name="Max Solver Iterations" type="int" value="200"/>
      <Parameter name="Relative Tolerance" type="double" value="1.0e-11"/>
      <ParameterList name="Direction">)" + direction + R"(</ParameterList>
      <ParameterList name="Line Search">)" + line_search + R"(</ParameterList>)" + more + R"(
    </ParameterList>)";
}

const std::string kNewton = R"(<Parameter name="Method" type="string" value="Newton"/>)";
const std::string kPolynomial = R"(<Parameter name="Method" type="string" value="Polynomial"/>)";

struct Result {
  std::vector<double> ux, uy;    // the last record's displacement
  std::vector<double> iterations;  // Nonlinear_Solver_Iterations per record
};

Result read_result(const std::string& file) {
  int cpu = 8, io = 0;
  float version = 0;
  Result r;
  const int exo = ex_open(file.c_str(), EX_READ, &cpu, &io, &version);
  if (exo < 0) return r;
  const int steps = static_cast<int>(ex_inquire_int(exo, EX_INQ_TIME));
  const int nodes = static_cast<int>(ex_inquire_int(exo, EX_INQ_NODES));
  r.ux.resize(nodes);
  r.uy.resize(nodes);
  ex_get_var(exo, steps, EX_NODAL, 1, 1, nodes, r.ux.data());
  ex_get_var(exo, steps, EX_NODAL, 2, 1, nodes, r.uy.data());
  for (int k = 1; k <= steps; ++k) {
    double v = 0;
    ex_get_var(exo, k, EX_GLOBAL, 1, 1, 1, &v);
    r.iterations.push_back(v);
  }
  ex_close(exo);
  return r;
}

Result run(const std::string& material, const std::string& solver_list) {
  TempDir dir;
  const std::string deck = replace_once(replace_once(kDeck, "MATERIAL", material), "SOLVER", solver_list);
  kerf_test::write_file(dir.file("bar.xml"), deck);
  const auto r = run_kerf({"bar.xml", "--quiet"}, dir.path());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return read_result(dir.file("bar.e"));
}

TEST(NoxQuasiStatic, EveryNoxMethodReachesQuasiStaticsAnswer) {
  // Small trust regions (the pulled end moves 0.1 mm in all), so that Cauchy and dogleg steps
  // are taken, with the old iterate's Jacobian applied after the trial moved the scene.
  const std::string region = R"(<ParameterList name="Trust Region">
        <Parameter name="Initial Trust Region Radius" type="double" value="0.00001"/>
        <Parameter name="Maximum Trust Region Radius" type="double" value="0.00002"/>
      </ParameterList>)";
  const struct {
    const char* name;
    std::string list;
  } variants[] = {
      {"line search Newton", nox("Line Search Based", kNewton, kPolynomial)},
      {"trust region", nox("Trust Region Based", kNewton, kPolynomial, region)},
      {"inexact trust region", nox("Inexact Trust Region Based", kNewton, kPolynomial, region)},
      {"nonlinear CG",
       nox("Line Search Based",
           R"(<Parameter name="Method" type="string" value="NonlinearCG"/>
              <ParameterList name="Nonlinear CG">
                <Parameter name="Precondition" type="string" value="On"/>
                <Parameter name="Orthogonalize" type="string" value="Polak-Ribiere"/>
                <Parameter name="Restart Frequency" type="int" value="1000"/>
              </ParameterList>)",
           R"(<Parameter name="Method" type="string" value="NonlinearCG"/>)")},
  };
  for (const char* material : {"Elastic", "Elastic Bond Based"}) {
    const Result want = run(material, kQuasiStatic);
    ASSERT_EQ(want.ux.size(), 24u);
    double scale = 0;
    for (size_t i = 0; i < 24; ++i) scale = std::max({scale, std::abs(want.ux[i]), std::abs(want.uy[i])});
    EXPECT_NEAR(scale, 1e-4, 1e-15);  // the pulled end
    for (const auto& v : variants) {
      const Result got = run(material, v.list);
      ASSERT_EQ(got.ux.size(), 24u) << material << ", " << v.name;
      for (size_t i = 0; i < 24; ++i) {
        EXPECT_NEAR(got.ux[i], want.ux[i], 1e-9 * scale) << material << ", " << v.name << ", point " << i + 1;
        EXPECT_NEAR(got.uy[i], want.uy[i], 1e-9 * scale) << material << ", " << v.name << ", point " << i + 1;
      }
      ASSERT_EQ(got.iterations.size(), 3u);
      EXPECT_GT(got.iterations[2], got.iterations[1]) << material << ", " << v.name;  // counted over the run
    }
  }
}

TEST(NoxQuasiStatic, NoxRefusingAListIsADeckError) {
  TempDir dir;
  const std::string bad = nox("Line Search Based", kNewton, kPolynomial + R"(<ParameterList name="Polynomial">
        <Parameter name="Interpolation Type" type="string" value="Quartic"/>
      </ParameterList>)");
  kerf_test::write_file(dir.file("bar.xml"), replace_once(replace_once(kDeck, "MATERIAL", "Elastic"), "SOLVER", bad));
  const auto r = run_kerf({"bar.xml"}, dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("Solver/NOXQuasiStatic: NOX does not accept these lists: "
                       "NOX::LineSearch::Polynomial::reset - Invalid \"Interpolation Type\""),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(kerf_test::file_exists(dir.file("bar.e")));
}

// A step NOX cannot finish is halved like QuasiStatic's, and past the limits the run stops with
// each attempt's residuals per NOX iteration.
TEST(NoxQuasiStatic, AStepNoxCannotSolveIsHalvedThenStops) {
  TempDir dir;
  std::string list = nox("Line Search Based", kNewton, kPolynomial);
  list = replace_once(list, R"(value="200")", R"(value="2")");
  list = replace_once(list, R"(<Parameter name="Relative Tolerance" type="double" value="1.0e-11"/>)",
                      R"(<Parameter name="Absolute Tolerance" type="double" value="1.0e-30"/>
      <ParameterList name="Adaptive Load-Stepping">
        <Parameter name="Maximum load step reductions in one step" type="int" value="1"/>
        <Parameter name="Maximum total load step reductions" type="int" value="1"/>
      </ParameterList>)");
  kerf_test::write_file(dir.file("bar.xml"), replace_once(replace_once(kDeck, "MATERIAL", "Elastic"), "SOLVER", list));
  const auto r = run_kerf({"bar.xml"}, dir.path());
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("load step to t = 0.5 not converged (not converged in 2 NOX iterations); halving it"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("residual (|r|_2) per NOX iteration of each attempt: [0 -> 0.5]"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("a larger 'Max Solver Iterations'"), std::string::npos) << r.err;
}

}  // namespace
