// Whole-deck checks (src/app/simulation.cpp) in process: a deck is read from a temp file and
// Simulation::setup() in check mode must throw a DeckError naming the deck path of the problem.
#include "app/simulation.hpp"
#include "core/deck.hpp"
#include "core/errors.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <mpi.h>

using kerf_test::replace_once;

namespace {

struct DeckCase {
  const char* name;
  const char* from;  // text of the valid YAML deck ...
  const char* to;    // ... replaced by this
  const char* path;  // DeckError::path() must be this
  const char* what;  // and the message must contain this
};

// setup() on `text` (written as deck.EXT); returns the DeckError, or fails the test.
kerf::DeckError setup_error(const std::string& text, const std::string& ext) {
  kerf_test::ensure_mpi();
  kerf_test::TempDir dir;
  const std::string file = dir.file("deck." + ext);
  kerf_test::write_file(file, text);
  kerf::RunOptions opt;
  opt.quiet = true;
  opt.check_only = true;
  opt.output_dir = dir.path();
  try {
    kerf::Simulation sim(kerf::read_deck(file), opt, MPI_COMM_WORLD);
    sim.setup();
  } catch (const kerf::DeckError& e) {
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"deck." + ext})) << "files written by a failed check";
    return e;
  }
  ADD_FAILURE() << "setup() accepted the deck";
  return kerf::DeckError("", "");
}

}  // namespace

const DeckCase kYamlCases[] = {
    {"MisspelledParameter", "Bulk Modulus:", "Bulk Modulous:", "Materials/My Material/Bulk Modulous",
     "unknown parameter for Elastic (did you mean 'Bulk Modulus'?)"},
    {"WrongTypeForDouble", "Density: 7800.0", "Density: abc", "Materials/My Material/Density",
     "value 'abc' is not a number"},
    {"MissingRequired", "      Density: 7800.0\n", "", "Materials/My Material/Density", "missing required parameter"},
    {"ZeroDensity", "Density: 7800.0", "Density: 0.0", "Materials/My Material/Density", "out of range (expected > 0"},
    {"NegativeModulus", "Bulk Modulus: 130.0e9", "Bulk Modulus: -130.0e9", "Materials/My Material/Bulk Modulus",
     "out of range (expected > 0"},
    {"ThreeElasticConstants", "Shear Modulus: 78.0e9", "Shear Modulus: 78.0e9\n      Poisson's Ratio: 0.25",
     "Materials/My Material", "give exactly two"},
    {"BadHorizonExpression", "Horizon: 1.5", "Horizon: \"1.5*\"", "Blocks/My Group of Blocks/Horizon",
     "cannot read expression '1.5*'"},
    {"FinalBeforeInitial", "Final Time: 0.00003", "Final Time: -0.00003", "Solver/Final Time",
     "must be greater than Initial Time"},
    {"FinalEqualsInitial", "Final Time: 0.00003", "Final Time: 0.0", "Solver/Final Time",
     "must be greater than Initial Time"},
    {"UnknownMaterialModel", "Material Model: \"Elastic\"", "Material Model: \"Elastc\"",
     "Materials/My Material/Material Model", "unknown material model 'Elastc' (did you mean 'Elastic'?)"},
    {"UnknownMaterialName", "Material: \"My Material\"", "Material: \"My Materal\"", "Blocks/My Group of Blocks/Material",
     "did you mean 'My Material'?"},
    {"BlockNotInMesh", "Block Names: \"block_1\"", "Block Names: \"block_2\"", "Blocks/My Group of Blocks/Block Names",
     "the mesh has no block 'block_2' (did you mean 'block_1'?)"},
    {"NodeSetNotInMesh", "Node Set: \"Left Node Set\"", "Node Set: \"Right Node Set\"",
     "Boundary Conditions/Left Velocity/Node Set", "no node set named 'Right Node Set'"},
    {"NodeSetIdNotInMesh", "Left Node Set: \"1\"", "Left Node Set: \"1 9\"", "Boundary Conditions/Left Node Set",
     "point id 9 is not in the discretization"},
    {"UnknownOutputVariable", "Dilatation: true", "Dilatacion: true", "Output/Output Variables/Dilatacion",
     "unknown output variable (did you mean 'Dilatation'?)"},
    {"UnknownTopLevelList", "  Materials:", "  Materails:", "Materails", "did you mean 'Materials'?"},
    {"UnknownIntegrator", "Verlet:", "Verlett:", "Solver/Verlett", "did you mean 'Verlet'?"},
    {"UnknownConditionType", "Type: \"Initial Velocity\"", "Type: \"Initial Velocty\"",
     "Boundary Conditions/Left Velocity/Type", "did you mean 'Initial Velocity'?"},
    {"BadCoordinate", "Coordinate: \"x\"", "Coordinate: \"w\"", "Boundary Conditions/Left Velocity/Coordinate",
     "is not one of"},
    {"BadValueExpression", "Value: \"-1.0\"", "Value: \"-1.0*\"", "Boundary Conditions/Left Velocity/Value",
     "cannot read expression"},
    {"ZeroGridPoints", "Number Points X: 4", "Number Points X: 0",
     "Discretization/TensorProduct3DMeshGenerator/Number Points X", "out of range"},
    {"UnknownDiscretizationType", "Type: \"PdQuickGrid\"", "Type: \"PdQuikGrid\"", "Discretization/Type",
     "did you mean 'PdQuickGrid'?"},
    {"BadInfluenceFunction", "    TensorProduct3DMeshGenerator:\n",
     "    Influence Function: \"1.0/zet\"\n    TensorProduct3DMeshGenerator:\n", "Discretization/Influence Function",
     "cannot read expression '1.0/zet'"},
    {"ZeroOutputFrequency", "Output Frequency: 1", "Output Frequency: 0", "Output/Output Frequency", "out of range"},
    {"NegativeFixedDt", "Fixed dt: 0.00001", "Fixed dt: -0.00001", "Solver/Verlet/Fixed dt", "out of range"},
    {"NegativeNumericalDamping", "Fixed dt: 0.00001", "Fixed dt: 0.00001\n      Numerical Damping: -0.01",
     "Solver/Verlet/Numerical Damping", "out of range"},
    {"NumericalDampingOfOne", "Fixed dt: 0.00001", "Fixed dt: 0.00001\n      Numerical Damping: 1.0",
     "Solver/Verlet/Numerical Damping", "expected >= 0 and < 1"},
    {"MisspelledRestartParameter", "  Materials:\n", "  Restart:\n    Interval Step: 5\n  Materials:\n",
     "Restart/Interval Step", "did you mean 'Interval Steps'?"},
    {"KeepNoCheckpoint", "  Materials:\n", "  Restart:\n    Keep: 0\n  Materials:\n", "Restart/Keep", "out of range"},
    {"ElasticSlipWithoutStickSlip", "  Materials:\n",
     "  Rigid Bodies:\n    Disc:\n      Shape: \"Sphere\"\n      Diameter: 0.5\n      Penalty Stiffness: 1.0e13\n"
     "      Friction Coefficient: 0.2\n      Elastic Slip: 0.001\n  Materials:\n",
     "Rigid Bodies/Disc/Elastic Slip", "an elastic slip belongs to Friction Model \"Stick Slip\""},
    {"NegativeElasticSlip", "  Materials:\n",
     "  Rigid Bodies:\n    Disc:\n      Shape: \"Sphere\"\n      Diameter: 0.5\n      Penalty Stiffness: 1.0e13\n"
     "      Friction Coefficient: 0.2\n      Friction Model: \"Stick Slip\"\n      Elastic Slip: -0.001\n  Materials:\n",
     "Rigid Bodies/Disc/Elastic Slip", "out of range"},
    {"RestartNotABool", "  Materials:\n", "  Restart: \"sometimes\"\n  Materials:\n", "Restart",
     "expected true/false (Peridigm's switch) or a list"},
};

// One test over the table (each MPI start costs ~0.3 s); SCOPED_TRACE names the failing case.
TEST(DeckCheck, YamlErrorsNameThePath) {
  for (const DeckCase& c : kYamlCases) {
    SCOPED_TRACE(c.name);
    const std::string deck = replace_once(kerf_test::valid_yaml_deck("out"), c.from, c.to);
    const kerf::DeckError e = setup_error(deck, "yaml");
    EXPECT_EQ(e.path(), c.path) << e.what();
    EXPECT_NE(std::string(e.what()).find(c.what), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind(std::string(c.path) + ": ", 0), 0u) << e.what();
  }
}

TEST(DeckCheck, ValidDecksPassAndBuildTheScene) {
  kerf_test::ensure_mpi();
  for (const char* ext : {"yaml", "xml"}) {
    kerf_test::TempDir dir;
    const std::string file = dir.file(std::string("deck.") + ext);
    kerf_test::write_file(file, ext[0] == 'y' ? kerf_test::valid_yaml_deck("out") : kerf_test::valid_xml_deck("out"));
    kerf::RunOptions opt;
    opt.quiet = true;
    opt.check_only = true;
    opt.output_dir = dir.path();
    kerf::Simulation sim(kerf::read_deck(file), opt, MPI_COMM_WORLD);
    ASSERT_NO_THROW(sim.setup()) << ext;
    kerf::Scene& s = sim.scene();
    EXPECT_EQ(s.cloud.size(), 4u);
    ASSERT_EQ(s.blocks.size(), 1u);
    EXPECT_EQ(s.blocks[0].name, "block_1");
    EXPECT_EQ(s.blocks[0].material->density(), 7800.0);
    EXPECT_EQ(s.blocks[0].material->bulk_modulus(), 130.0e9);
    // 4 points on a line, spacing 1, horizon 1.5 (box of 2 cells): 2 + 3 + 3 + 2 bonds.
    EXPECT_EQ(s.global_bonds, 10);
    ASSERT_EQ(s.conditions.size(), 1u);
    EXPECT_EQ(s.conditions[0]->points().size(), 1u);
    EXPECT_TRUE(sim.outputs().empty());  // check mode opens no output
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{std::string("deck.") + ext}));
  }
}

TEST(DeckCheck, XmlMisspelledParameter) {
  const std::string deck =
      replace_once(kerf_test::valid_xml_deck("out"), "name=\"Bulk Modulus\"", "name=\"Bulk Modulous\"");
  const kerf::DeckError e = setup_error(deck, "xml");
  EXPECT_EQ(e.path(), "Materials/My Material/Bulk Modulous");
  EXPECT_NE(std::string(e.what()).find("did you mean 'Bulk Modulus'?"), std::string::npos) << e.what();
}

TEST(DeckCheck, XmlStringWhereNumberExpected) {
  const std::string deck = replace_once(kerf_test::valid_xml_deck("out"),
                                        "name=\"Density\" type=\"double\" value=\"7800.0\"",
                                        "name=\"Density\" type=\"string\" value=\"abc\"");
  const kerf::DeckError e = setup_error(deck, "xml");
  EXPECT_EQ(e.path(), "Materials/My Material/Density");
  EXPECT_NE(std::string(e.what()).find("value 'abc' is not a number"), std::string::npos) << e.what();
}

TEST(DeckCheck, XmlTypedValueThatIsNotANumber) {
  const std::string deck = replace_once(kerf_test::valid_xml_deck("out"),
                                        "name=\"X Origin\" type=\"double\" value=\"0.0\"",
                                        "name=\"X Origin\" type=\"double\" value=\"abc\"");
  const kerf::DeckError e = setup_error(deck, "xml");
  EXPECT_NE(std::string(e.what()).find("X Origin"), std::string::npos) << e.what();
  const std::string deck2 = replace_once(kerf_test::valid_xml_deck("out"),
                                         "name=\"Number Points X\" type=\"int\" value=\"4\"",
                                         "name=\"Number Points X\" type=\"int\" value=\"4.5\"");
  const kerf::DeckError e2 = setup_error(deck2, "xml");
  EXPECT_NE(std::string(e2.what()).find("Number Points X"), std::string::npos) << e2.what();
}

TEST(DeckCheck, NonPositiveHorizonIsDeckError) {
  // (The path is checked by HorizonErrorNamesTheHorizonParameter, skipped as a bug.)
  const kerf::DeckError neg =
      setup_error(replace_once(kerf_test::valid_yaml_deck("out"), "Horizon: 1.5", "Horizon: -1.5"), "yaml");
  EXPECT_EQ(neg.path().rfind("Blocks", 0), 0u) << neg.what();
  EXPECT_NE(std::string(neg.what()).find("at point 1 of block 'block_1' must be a positive number"), std::string::npos) << neg.what();
  // An expression that is 0 from x = 2 on: point 3 (x = 2.5) is the first without a horizon.
  const kerf::DeckError zero = setup_error(
      replace_once(kerf_test::valid_yaml_deck("out"), "Horizon: 1.5",
                   "Horizon: \"if(x < 2){value = 1.5;} else{value = 0.0;}\""),
      "yaml");
  EXPECT_NE(std::string(zero.what()).find("at point 3 of block 'block_1' must be a positive number"), std::string::npos)
      << zero.what();
}

TEST(DeckCheck, HorizonErrorNamesTheHorizonParameter) {
  const std::string deck = replace_once(kerf_test::valid_yaml_deck("out"), "Horizon: 1.5", "Horizon: -1.5");
  EXPECT_EQ(setup_error(deck, "yaml").path(), "Blocks/My Group of Blocks/Horizon");
}

TEST(DeckCheck, TimeErrorShowsTheValuesGiven) {
  std::string deck = replace_once(kerf_test::valid_yaml_deck("out"), "Initial Time: 0.0", "Initial Time: 5.0e-8");
  deck = replace_once(deck, "Final Time: 0.00003", "Final Time: 2.0e-8");
  const kerf::DeckError e = setup_error(deck, "yaml");
  EXPECT_EQ(e.path(), "Solver/Final Time");
  EXPECT_NE(std::string(e.what()).find("2e-08"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("5e-08"), std::string::npos) << e.what();
}

TEST(DeckCheck, NodeSetSuggestionUsesTheDeckSpelling) {
  const std::string deck =
      replace_once(kerf_test::valid_yaml_deck("out"), "Node Set: \"Left Node Set\"", "Node Set: \"Left Node St\"");
  const kerf::DeckError e = setup_error(deck, "yaml");
  EXPECT_NE(std::string(e.what()).find("did you mean 'Left Node Set'?"), std::string::npos) << e.what();
}

TEST(DeckCheck, NodeSetNamesCompareTidied) {
  // Peridigm compares node set names upper-cased with spaces as underscores.
  const std::string deck =
      replace_once(kerf_test::valid_yaml_deck("out"), "Node Set: \"Left Node Set\"", "Node Set: \"LEFT_NODE_SET\"");
  kerf_test::ensure_mpi();
  kerf_test::TempDir dir;
  kerf_test::write_file(dir.file("deck.yaml"), deck);
  kerf::RunOptions opt;
  opt.quiet = true;
  opt.check_only = true;
  kerf::Simulation sim(kerf::read_deck(dir.file("deck.yaml")), opt, MPI_COMM_WORLD);
  ASSERT_NO_THROW(sim.setup());
  ASSERT_EQ(sim.scene().conditions.size(), 1u);
  const auto& pts = sim.scene().conditions[0]->points();
  ASSERT_EQ(pts.size(), 1u);
  EXPECT_EQ(sim.scene().local_ids[pts[0]], 1);  // the point with id 1
}

TEST(DeckCheck, UnreadableDeck) {
  kerf_test::TempDir dir;
  EXPECT_THROW(kerf::read_deck(dir.file("none.yaml")), kerf::DeckError);
  kerf_test::write_file(dir.file("bad.xml"), "<ParameterList><Parameter name=\"a\"");
  try {
    kerf::read_deck(dir.file("bad.xml"));
    ADD_FAILURE() << "no error";
  } catch (const kerf::DeckError& e) {
    EXPECT_NE(std::string(e.what()).find("as XML"), std::string::npos) << e.what();
  }
}

TEST(DeckCheck, ReadDeckUnwrapsPeridigmAndResolvesPaths) {
  kerf_test::TempDir dir;
  kerf_test::write_file(dir.file("d.yaml"), "Peridigm:\n  Verbose: false\n  Discretization:\n    Type: \"Exodus\"\n");
  const kerf::Deck d = kerf::read_deck(dir.file("d.yaml"));
  EXPECT_TRUE(d.params->isSublist("Discretization"));
  EXPECT_FALSE(d.params->isSublist("Peridigm"));
  EXPECT_EQ(d.folder, dir.path());
  EXPECT_EQ(d.resolve("mesh.g"), dir.path() + "/mesh.g");
  EXPECT_EQ(d.resolve("/abs/mesh.g"), "/abs/mesh.g");
  // No extension: YAML unless the first character is '<'.
  kerf_test::write_file(dir.file("noext"), "\n  <ParameterList>\n<Parameter name=\"A\" type=\"int\" value=\"3\"/>\n</ParameterList>\n");
  EXPECT_EQ(kerf::read_deck(dir.file("noext")).params->get<int>("A"), 3);
}

TEST(DeckCheck, NeighborOptionsReachTheSearch) {
  // Deck options of the Discretization list change the bonds the scene gets.
  kerf_test::ensure_mpi();
  auto bonds = [](const std::string& deck, const std::string& mesh = "") {
    kerf_test::TempDir dir;
    kerf_test::write_file(dir.file("deck.yaml"), deck);
    if (!mesh.empty()) kerf_test::write_file(dir.file("points.txt"), mesh);
    kerf::RunOptions opt;
    opt.quiet = true;
    opt.check_only = true;
    kerf::Simulation sim(kerf::read_deck(dir.file("deck.yaml")), opt, MPI_COMM_WORLD);
    sim.setup();
    return sim.scene().global_bonds;
  };
  const std::string grid = kerf_test::valid_yaml_deck("out");
  EXPECT_EQ(bonds(grid), 10);  // box: +-2 cells
  // Spherical: |xi| < 1.5, neighbours at distance 1 only: 3 pairs.
  EXPECT_EQ(bonds(replace_once(grid, "    TensorProduct3DMeshGenerator:\n",
                               "    NeighborhoodType: \"Spherical\"\n    TensorProduct3DMeshGenerator:\n")),
            6);
  // A disk in the plane x = 2 (between points 2 and 3) cuts the bonds 1-3, 2-3, 2-4 of the box.
  EXPECT_EQ(bonds(replace_once(grid, "    TensorProduct3DMeshGenerator:\n",
                               "    Bond Filters:\n"
                               "      My Disk:\n"
                               "        Type: \"Disk\"\n"
                               "        Center_X: 2.0\n        Center_Y: 0.5\n        Center_Z: 0.5\n"
                               "        Normal_X: 1.0\n        Normal_Y: 0.0\n        Normal_Z: 0.0\n"
                               "        Radius: 1.0\n"
                               "    TensorProduct3DMeshGenerator:\n")),
            4);
  // Text File with two blocks; Omit Bonds Between Blocks removes the bond 2-3 (both directions).
  std::string text = replace_once(grid, "Type: \"PdQuickGrid\"", "Type: \"Text File\"\n    Input Mesh File: \"points.txt\"");
  const size_t a = text.find("    TensorProduct3DMeshGenerator:"), b = text.find("  Materials:");
  text = text.substr(0, a) + text.substr(b);
  text = replace_once(text, "Block Names: \"block_1\"", "Block Names: \"block_1 block_2\"");
  const std::string mesh = "0.5 0.5 0.5 1 1.0\n1.5 0.5 0.5 1 1.0\n2.5 0.5 0.5 2 1.0\n3.5 0.5 0.5 2 1.0\n";
  EXPECT_EQ(bonds(text, mesh), 6);  // a general cloud: |xi| <= 1.5
  EXPECT_EQ(bonds(replace_once(text, "Input Mesh File: \"points.txt\"",
                               "Input Mesh File: \"points.txt\"\n    Omit Bonds Between Blocks: \"All\""),
                  mesh),
            4);
}
