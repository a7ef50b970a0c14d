// Tolerances as exodiff defines them: a type, a value and a floor below which values are equal.
#pragma once

#include <string>

namespace kerf::diff {

enum class ToleranceType {
  Absolute,  // |a - b|
  Relative,  // |a - b| / max(|a|, |b|)
  Combined,  // |a - b| / max(1, |a|, |b|): absolute near zero, relative for large values
  Ignore,    // never differs
};

const char* to_string(ToleranceType type);

struct Tolerance {
  ToleranceType type = ToleranceType::Relative;
  double value = 1.0e-6;
  // Values with |a| <= floor and |b| <= floor are equal whatever the type (exodiff's "new" floor).
  double floor = 0.0;

  // The measure of difference this tolerance bounds; 0 inside the floor, +inf if either is NaN
  // (a NaN must never pass a comparison, and must show up as the worst difference).
  double delta(double a, double b) const;
  bool exceeded(double a, double b) const { return delta(a, b) > value; }

  // "absolute 1e-09", "relative 1e-06 floor 1e-12", "ignore".
  std::string describe() const;
};

}  // namespace kerf::diff
