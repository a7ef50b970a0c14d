// ComponentSpec::check: unknown names (did-you-mean), types, required values, ranges, defaults.
#include "core/errors.hpp"
#include "core/param_spec.hpp"
#include "core/registry.hpp"
#include "materials/material.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using kerf::ComponentSpec;
using kerf::DeckError;
using Teuchos::ParameterList;

namespace {

// The message of the DeckError `f` throws ("" and a test failure when it throws none).
template <class F>
std::string deck_error(F&& f, std::string* path = nullptr) {
  try {
    f();
  } catch (const DeckError& e) {
    if (path) *path = e.path();
    return e.what();
  }
  ADD_FAILURE() << "expected a kerf::DeckError";
  return "";
}

ComponentSpec sample_spec() {
  ComponentSpec s("Sample", "a component for tests");
  s.required_double("Bulk Modulus", "Pa", "bulk modulus", 0.0, true)
      .optional_double("Shear Modulus", 2.5, "Pa", "shear modulus", 0.0, true)
      .optional_double("Temperature", 0.0, "K", "absolute temperature", 0.0, false)
      .optional_int("Count", 3, "a count", 1)
      .optional_bool("Verbose", false, "talk")
      .optional_string("Shape", "Box", "neighborhood shape", {"Box", "Spherical"})
      .optional_string("Label", "", "free text")
      .required_expression("Value", "m", "an expression")
      .sublist("Details", "a sublist");
  return s;
}

ParameterList sample_list() {
  ParameterList l;
  l.set("Bulk Modulus", 1.0e9);
  l.set("Value", std::string("2*x"));
  return l;
}

}  // namespace

TEST(ParamSpec, AcceptsValidListAndFillsDefaults) {
  ParameterList l = sample_list();
  sample_spec().check(l, "Materials/M");
  EXPECT_EQ(l.get<double>("Bulk Modulus"), 1.0e9);
  EXPECT_EQ(l.get<double>("Shear Modulus"), 2.5);
  EXPECT_EQ(l.get<double>("Temperature"), 0.0);
  EXPECT_EQ(l.get<int>("Count"), 3);
  EXPECT_EQ(l.get<bool>("Verbose"), false);
  EXPECT_EQ(l.get<std::string>("Shape"), "Box");
  EXPECT_EQ(l.get<std::string>("Label"), "");
  EXPECT_FALSE(l.isParameter("Details"));  // an optional sublist is not invented
}

TEST(ParamSpec, UnknownParameterSuggestsClosestNameWithFullPath) {
  ParameterList l = sample_list();
  l.set("Bulk Modulous", 1.0);
  std::string path;
  const std::string msg = deck_error([&] { sample_spec().check(l, "Materials/My Material"); }, &path);
  EXPECT_EQ(path, "Materials/My Material/Bulk Modulous");
  EXPECT_NE(msg.find("Materials/My Material/Bulk Modulous"), std::string::npos) << msg;
  EXPECT_NE(msg.find("did you mean 'Bulk Modulus'?"), std::string::npos) << msg;
}

TEST(ParamSpec, UnknownParameterFarFromEveryNameHasNoSuggestion) {
  ParameterList l = sample_list();
  l.set("Zebra Crossing Width", 1.0);
  const std::string msg = deck_error([&] { sample_spec().check(l, "X"); });
  EXPECT_NE(msg.find("X/Zebra Crossing Width: unknown parameter for Sample"), std::string::npos) << msg;
  EXPECT_EQ(msg.find("did you mean"), std::string::npos) << msg;
}

TEST(ParamSpec, DidYouMean) {
  const std::vector<std::string> names = {"Bulk Modulus", "Shear Modulus", "Density"};
  EXPECT_EQ(kerf::did_you_mean("Bulk Modulous", names), "Bulk Modulus");
  EXPECT_EQ(kerf::did_you_mean("bulk modulus", names), "Bulk Modulus");  // case is not an edit
  EXPECT_EQ(kerf::did_you_mean("Densty", names), "Density");
  EXPECT_EQ(kerf::did_you_mean("Horizon", names), "");
  EXPECT_EQ(kerf::did_you_mean_hint("Densty", names), " (did you mean 'Density'?)");
  EXPECT_EQ(kerf::did_you_mean_hint("Horizon", names), "");
}

TEST(ParamSpec, PatternAcceptsMatchingNames) {
  ComponentSpec s("S", "");
  s.optional_bool("Verbose", false, "")
      .allow_pattern([](const std::string& n) { return n.rfind("Solver", 0) == 0; }, "Solver...");
  ParameterList l;
  l.sublist("Solver 2");
  EXPECT_NO_THROW(s.check(l, ""));
  l.set("Slover", 1);
  const std::string msg = deck_error([&] { s.check(l, ""); });
  EXPECT_NE(msg.find("Slover: unknown parameter"), std::string::npos) << msg;
}

TEST(ParamSpec, MissingRequiredValueNamesPathTypeAndUnit) {
  ParameterList l;
  l.set("Value", std::string("1"));
  std::string path;
  const std::string msg = deck_error([&] { sample_spec().check(l, "Materials/M"); }, &path);
  EXPECT_EQ(path, "Materials/M/Bulk Modulus");
  EXPECT_NE(msg.find("missing required parameter"), std::string::npos) << msg;
  EXPECT_NE(msg.find("Pa"), std::string::npos) << msg;
}

TEST(ParamSpec, WrongTypeForDouble) {
  ParameterList l = sample_list();
  l.set("Bulk Modulus", std::string("abc"));
  std::string path;
  const std::string msg = deck_error([&] { sample_spec().check(l, "Materials/M"); }, &path);
  EXPECT_EQ(path, "Materials/M/Bulk Modulus");
  EXPECT_NE(msg.find("value 'abc' is not a number"), std::string::npos) << msg;

  l.set("Bulk Modulus", std::string("1.5e9x"));  // trailing junk
  EXPECT_NE(deck_error([&] { sample_spec().check(l, "M"); }).find("is not a number"), std::string::npos);
  l.set("Bulk Modulus", true);
  EXPECT_NE(deck_error([&] { sample_spec().check(l, "M"); }).find("is not a number"), std::string::npos);
}

TEST(ParamSpec, NumbersAsStringsAndIntsAreConverted) {
  // What a YAML reader may hand over for the same deck.
  ParameterList l = sample_list();
  l.set("Bulk Modulus", std::string(" 1.5e9 "));
  l.set("Shear Modulus", 7);
  l.set("Count", std::string("12"));
  l.set("Verbose", std::string("TRUE"));
  sample_spec().check(l, "M");
  EXPECT_EQ(l.get<double>("Bulk Modulus"), 1.5e9);
  EXPECT_EQ(l.get<double>("Shear Modulus"), 7.0);
  EXPECT_EQ(l.get<int>("Count"), 12);
  EXPECT_EQ(l.get<bool>("Verbose"), true);
}

TEST(ParamSpec, WrongTypeForIntBoolStringList) {
  {
    ParameterList l = sample_list();
    l.set("Count", std::string("2.5"));
    EXPECT_NE(deck_error([&] { sample_spec().check(l, "M"); }).find("M/Count: value '2.5' is not an integer"),
              std::string::npos);
  }
  {
    ParameterList l = sample_list();
    l.set("Count", 2.0);  // a double where an int is expected
    EXPECT_NE(deck_error([&] { sample_spec().check(l, "M"); }).find("is not an integer"), std::string::npos);
  }
  {
    ParameterList l = sample_list();
    l.set("Verbose", std::string("yes"));
    EXPECT_NE(deck_error([&] { sample_spec().check(l, "M"); }).find("M/Verbose: value 'yes' is not true or false"),
              std::string::npos);
  }
  {
    ParameterList l = sample_list();
    l.set("Label", 3.0);
    EXPECT_NE(deck_error([&] { sample_spec().check(l, "M"); }).find("M/Label: value '3' is not a string"),
              std::string::npos);
  }
  {
    ParameterList l = sample_list();
    l.set("Details", 1);
    EXPECT_NE(deck_error([&] { sample_spec().check(l, "M"); }).find("M/Details: value '1' is not a parameter list"),
              std::string::npos);
  }
}

TEST(ParamSpec, RangesExclusiveAndInclusive) {
  auto with = [](const std::string& name, double v) {
    ParameterList l = sample_list();
    l.set(name, v);
    return l;
  };
  // Bulk Modulus: > 0.
  {
    ParameterList l = with("Bulk Modulus", 0.0);
    std::string path;
    const std::string msg = deck_error([&] { sample_spec().check(l, "Materials/M"); }, &path);
    EXPECT_EQ(path, "Materials/M/Bulk Modulus");
    EXPECT_NE(msg.find("out of range (expected > 0, in Pa)"), std::string::npos) << msg;
  }
  {
    ParameterList l = with("Bulk Modulus", -1.0e9);
    EXPECT_THROW(sample_spec().check(l, "M"), DeckError);
  }
  {
    ParameterList l = with("Bulk Modulus", 1e-300);
    EXPECT_NO_THROW(sample_spec().check(l, "M"));
  }
  // Temperature: >= 0.
  {
    ParameterList l = with("Temperature", 0.0);
    EXPECT_NO_THROW(sample_spec().check(l, "M"));
  }
  {
    ParameterList l = with("Temperature", -1e-300);
    const std::string msg = deck_error([&] { sample_spec().check(l, "M"); });
    EXPECT_NE(msg.find("expected >= 0, in K"), std::string::npos) << msg;
  }
  // Count: int >= 1.
  {
    ParameterList l = sample_list();
    l.set("Count", 0);
    EXPECT_NE(deck_error([&] { sample_spec().check(l, "M"); }).find("M/Count: value 0 is out of range"),
              std::string::npos);
  }
  // Upper bound.
  {
    ComponentSpec s("S", "");
    s.add({"Ratio", kerf::ParamType::Double, true, "", "", "a ratio", -1.0, 0.5});
    ParameterList ok, high;
    ok.set("Ratio", 0.5);
    high.set("Ratio", 0.5000001);
    EXPECT_NO_THROW(s.check(ok, "P"));
    const std::string msg = deck_error([&] { s.check(high, "P"); });
    EXPECT_NE(msg.find("P/Ratio"), std::string::npos);
    EXPECT_NE(msg.find("<= 0.5"), std::string::npos) << msg;
  }
}

TEST(ParamSpec, NonFiniteNumbersAreRejected) {
  for (const char* text : {"nan", "inf", "-inf"}) {
    ParameterList l = sample_list();
    l.set("Temperature", std::string(text));
    const std::string msg = deck_error([&] { sample_spec().check(l, "M"); });
    EXPECT_NE(msg.find("M/Temperature"), std::string::npos) << text << ": " << msg;
  }
}

TEST(ParamSpec, ChoicesWithSuggestion) {
  ParameterList l = sample_list();
  l.set("Shape", std::string("Spherical"));
  EXPECT_NO_THROW(sample_spec().check(l, "D"));
  l.set("Shape", std::string("Sphericl"));
  std::string path;
  const std::string msg = deck_error([&] { sample_spec().check(l, "D"); }, &path);
  EXPECT_EQ(path, "D/Shape");
  EXPECT_NE(msg.find("is not one of 'Box', 'Spherical'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("did you mean 'Spherical'?"), std::string::npos) << msg;
}

TEST(ParamSpec, NumberForExpressionIsKeptExactAsText) {
  ParameterList l = sample_list();
  l.set("Value", 0.1);
  sample_spec().check(l, "M");
  ASSERT_TRUE(l.isType<std::string>("Value"));
  EXPECT_EQ(std::stod(l.get<std::string>("Value")), 0.1);  // 17 digits: round-trips exactly
  l.set("Value", 3);
  sample_spec().check(l, "M");
  EXPECT_EQ(l.get<std::string>("Value"), "3");
}

TEST(ParamSpec, DefaultValueKeepsAllDigits) {
  ComponentSpec s("S", "");
  s.optional_double("Tolerance", 1.23456789e-3, "", "a tolerance");
  ParameterList l;
  s.check(l, "");
  EXPECT_EQ(l.get<double>("Tolerance"), 1.23456789e-3);
}

TEST(ParamSpec, TypedGetters) {
  ParameterList l;
  l.set("d", std::string("2.5"));
  l.set("i", std::string("4"));
  l.set("b", std::string("False"));
  l.set("s", 1.5);
  l.set("bad", std::string("x"));
  EXPECT_EQ(kerf::get_double(l, "d", "P"), 2.5);
  EXPECT_EQ(kerf::get_int(l, "i", "P"), 4);
  EXPECT_EQ(kerf::get_bool(l, "b", "P"), false);
  EXPECT_EQ(kerf::get_string(l, "s", "P"), "1.5");
  std::string path;
  deck_error([&] { kerf::get_double(l, "bad", "P/Q"); }, &path);
  EXPECT_EQ(path, "P/Q/bad");
  deck_error([&] { kerf::get_int(l, "missing", "P"); }, &path);
  EXPECT_EQ(path, "P/missing");
  EXPECT_THROW(kerf::get_int(l, "d", "P"), DeckError);
  EXPECT_THROW(kerf::get_bool(l, "bad", "P"), DeckError);
}

TEST(ParamSpec, ReferenceListsParameters) {
  const auto* e = kerf::Registry<kerf::Material>::instance().find("Elastic");
  ASSERT_NE(e, nullptr);
  const std::string ref = e->spec().reference();
  EXPECT_EQ(ref.rfind("Elastic\n", 0), 0u) << ref;
  for (const char* p : {"Bulk Modulus", "Shear Modulus", "Young's Modulus", "Poisson's Ratio", "Density"})
    EXPECT_NE(ref.find(p), std::string::npos) << p;
  EXPECT_NE(ref.find("Density (a number, kg/m^3, required) > 0"), std::string::npos) << ref;
}
