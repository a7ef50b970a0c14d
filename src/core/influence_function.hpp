#pragma once
// The influence function omega(zeta, horizon) weighting each bond of length zeta (Peridigm's
// "Influence Function", one per run, set in the Discretization list).
#include "core/expression.hpp"

#include <memory>
#include <string>

namespace kerf {

class InfluenceFunction {
 public:
  enum class Kind { One, ParabolicDecay, Gaussian, Expression };
  // `text`: "One", "Parabolic Decay", "Gaussian", or an expression of zeta and horizon ("1.0/zeta").
  InfluenceFunction(const std::string& text, const std::string& deck_path);
  InfluenceFunction() : kind_(Kind::One) {}

  Kind kind() const { return kind_; }
  double operator()(double zeta, double horizon) const {
    switch (kind_) {
      case Kind::One: return 1.0;
      case Kind::ParabolicDecay: {
        // Peridigm's: flat to half the horizon, then -4r^2 + 4r down to 0 at the horizon.
        const double r = zeta / horizon;
        return r < 0.5 ? 1.0 : -4.0 * r * r + 4.0 * r;
      }
      case Kind::Gaussian: return gaussian(zeta, horizon);
      case Kind::Expression: return (*expr_)(zeta, horizon);
    }
    return 1.0;
  }

 private:
  static double gaussian(double zeta, double horizon);
  Kind kind_;
  std::shared_ptr<kerf::Expression> expr_;
};

}  // namespace kerf
