#include "core/influence_function.hpp"

#include <cmath>

namespace kerf {

InfluenceFunction::InfluenceFunction(const std::string& text, const std::string& deck_path) {
  if (text == "One") kind_ = Kind::One;
  else if (text == "Parabolic Decay") kind_ = Kind::ParabolicDecay;
  else if (text == "Gaussian") kind_ = Kind::Gaussian;
  else {
    kind_ = Kind::Expression;
    expr_ = std::make_shared<kerf::Expression>(text, std::vector<std::string>{"zeta", "horizon"}, deck_path);
  }
}

// Peridigm's Gaussian influence function.
double InfluenceFunction::gaussian(double zeta, double horizon) { return std::exp(-(zeta * zeta) / (horizon * horizon)); }

}  // namespace kerf
