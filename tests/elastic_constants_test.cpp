// ElasticConstants: any two of K, G, E, nu give K and G; three or one are errors.
#include "materials/elastic_constants.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

const double K = 130.0e9, G = 78.0e9;
const double E = 9 * K * G / (3 * K + G);               // 195.39e9
const double NU = (3 * K - 2 * G) / (2 * (3 * K + G));  // 0.2525...

Teuchos::ParameterList given(std::initializer_list<std::pair<const char*, double>> values) {
  Teuchos::ParameterList p;
  for (const auto& v : values) p.set(v.first, v.second);
  return p;
}

}  // namespace

TEST(ElasticConstants, AnyTwoRoundTrip) {
  const std::pair<const char*, double> k{"Bulk Modulus", K}, g{"Shear Modulus", G}, e{"Young's Modulus", E},
      nu{"Poisson's Ratio", NU};
  for (const auto& p : {given({k, g}), given({e, nu}), given({k, e}), given({k, nu}), given({g, e}), given({g, nu})}) {
    const kerf::ElasticConstants c = kerf::read_elastic_constants(p, "Materials/M");
    EXPECT_NEAR(c.bulk, K, 1e-12 * K) << p;
    EXPECT_NEAR(c.shear, G, 1e-12 * G) << p;
  }
}

TEST(ElasticConstants, KnownValues) {
  // E = 200 GPa, nu = 0.25: K = E / (3 (1 - 2 nu)) = 133.33 GPa, G = E / (2 (1 + nu)) = 80 GPa.
  const auto c = kerf::read_elastic_constants(given({{"Young's Modulus", 200e9}, {"Poisson's Ratio", 0.25}}), "M");
  EXPECT_NEAR(c.bulk, 200e9 / 1.5, 1e-3);
  EXPECT_NEAR(c.shear, 80e9, 1e-3);
  // nu = 0: K = E / 3, G = E / 2.
  const auto z = kerf::read_elastic_constants(given({{"Young's Modulus", 6.0}, {"Poisson's Ratio", 0.0}}), "M");
  EXPECT_DOUBLE_EQ(z.bulk, 2.0);
  EXPECT_DOUBLE_EQ(z.shear, 3.0);
}

TEST(ElasticConstants, ThreeOrOneGivenIsAnError) {
  for (const auto& p : {given({{"Bulk Modulus", K}, {"Shear Modulus", G}, {"Young's Modulus", E}}),
                        given({{"Bulk Modulus", K}}), given({})}) {
    try {
      kerf::read_elastic_constants(p, "Materials/My Material");
      ADD_FAILURE() << "no error for " << p;
    } catch (const kerf::DeckError& err) {
      EXPECT_EQ(err.path(), "Materials/My Material");
      EXPECT_NE(std::string(err.what()).find("give exactly two"), std::string::npos) << err.what();
    }
  }
}

TEST(ElasticConstants, NonPositiveResultIsAnError) {
  // E > 9K gives a negative shear modulus.
  EXPECT_THROW(kerf::read_elastic_constants(given({{"Bulk Modulus", 1.0}, {"Young's Modulus", 10.0}}), "M"),
               kerf::DeckError);
  // nu < 0 with K, G: fine (auxetic); G, E with E > 3G... gives K < 0 when E > 3G is too large.
  EXPECT_THROW(kerf::read_elastic_constants(given({{"Shear Modulus", 1.0}, {"Young's Modulus", 3.5}}), "M"),
               kerf::DeckError);
}

TEST(ElasticConstants, SingularCombinationsAreErrors) {
  EXPECT_THROW(kerf::read_elastic_constants(given({{"Young's Modulus", 1e9}, {"Poisson's Ratio", 0.5}}), "M"),
               kerf::DeckError);
  EXPECT_THROW(kerf::read_elastic_constants(given({{"Young's Modulus", 1e9}, {"Poisson's Ratio", -1.0}}), "M"),
               kerf::DeckError);
  EXPECT_THROW(kerf::read_elastic_constants(given({{"Bulk Modulus", 1.0}, {"Young's Modulus", 9.0}}), "M"),
               kerf::DeckError);
  EXPECT_THROW(kerf::read_elastic_constants(given({{"Shear Modulus", 1.0}, {"Young's Modulus", 3.0}}), "M"),
               kerf::DeckError);
}

TEST(ElasticConstants, SpecRanges) {
  kerf::ComponentSpec s("Elastic", "");
  kerf::add_elastic_constant_params(s);
  Teuchos::ParameterList ok = given({{"Bulk Modulus", K}, {"Poisson's Ratio", 0.3}});
  EXPECT_NO_THROW(s.check(ok, "M"));
  Teuchos::ParameterList bad_nu = given({{"Bulk Modulus", K}, {"Poisson's Ratio", 0.6}});
  EXPECT_THROW(s.check(bad_nu, "M"), kerf::DeckError);
  Teuchos::ParameterList bad_k = given({{"Bulk Modulus", 0.0}, {"Poisson's Ratio", 0.3}});
  try {
    s.check(bad_k, "Materials/M");
    ADD_FAILURE() << "no error";
  } catch (const kerf::DeckError& e) {
    EXPECT_EQ(e.path(), "Materials/M/Bulk Modulus");
  }
}
