#pragma once
// Isotropic elastic constants: a deck may give any two of Bulk Modulus, Shear Modulus, Young's
// Modulus and Poisson's Ratio (as Peridigm accepts); the others follow.
#include "core/errors.hpp"
#include "core/param_spec.hpp"

#include <cmath>

namespace kerf {

struct ElasticConstants {
  double bulk = 0, shear = 0;
};

inline ComponentSpec& add_elastic_constant_params(ComponentSpec& s) {
  ParamSpec k{"Bulk Modulus", ParamType::Double, false, "", "Pa", "bulk modulus K (give two of K, G, E, nu)", 0.0};
  k.min_exclusive = true;
  s.add(k);
  ParamSpec g{"Shear Modulus", ParamType::Double, false, "", "Pa", "shear modulus G", 0.0};
  g.min_exclusive = true;
  s.add(g);
  ParamSpec e{"Young's Modulus", ParamType::Double, false, "", "Pa", "Young's modulus E", 0.0};
  e.min_exclusive = true;
  s.add(e);
  ParamSpec nu{"Poisson's Ratio", ParamType::Double, false, "", "", "Poisson's ratio nu (-1 < nu < 0.5)", -1.0, 0.5};
  nu.min_exclusive = true;
  nu.max_exclusive = true;
  s.add(nu);
  return s;
}

inline ElasticConstants read_elastic_constants(const Teuchos::ParameterList& p, const std::string& path) {
  auto has = [&](const char* n) { return p.isParameter(n); };
  auto get = [&](const char* n) { return get_double(p, n, path); };
  int given = has("Bulk Modulus") + has("Shear Modulus") + has("Young's Modulus") + has("Poisson's Ratio");
  if (given != 2)
    throw DeckError(path, "give exactly two of 'Bulk Modulus', 'Shear Modulus', 'Young's Modulus', 'Poisson's Ratio' (" +
                              std::to_string(given) + " given)");
  ElasticConstants c;
  if (has("Bulk Modulus") && has("Shear Modulus")) c = {get("Bulk Modulus"), get("Shear Modulus")};
  else if (has("Young's Modulus") && has("Poisson's Ratio")) {
    double E = get("Young's Modulus"), nu = get("Poisson's Ratio");
    c = {E / (3 * (1 - 2 * nu)), E / (2 * (1 + nu))};
  } else if (has("Bulk Modulus") && has("Young's Modulus")) {
    double K = get("Bulk Modulus"), E = get("Young's Modulus");
    c = {K, 3 * K * E / (9 * K - E)};
  } else if (has("Bulk Modulus") && has("Poisson's Ratio")) {
    double K = get("Bulk Modulus"), nu = get("Poisson's Ratio");
    c = {K, 3 * K * (1 - 2 * nu) / (2 * (1 + nu))};
  } else if (has("Shear Modulus") && has("Young's Modulus")) {
    double G = get("Shear Modulus"), E = get("Young's Modulus");
    c = {E * G / (3 * (3 * G - E)), G};
  } else {
    double G = get("Shear Modulus"), nu = get("Poisson's Ratio");
    c = {2 * G * (1 + nu) / (3 * (1 - 2 * nu)), G};
  }
  if (!(c.bulk > 0) || !(c.shear > 0) || !std::isfinite(c.bulk) || !std::isfinite(c.shear))
    throw DeckError(path, "the elastic constants given make a non-positive bulk or shear modulus (K = " +
                              format_number(c.bulk) + ", G = " + format_number(c.shear) + "): they must be positive and finite)");
  return c;
}

}  // namespace kerf
