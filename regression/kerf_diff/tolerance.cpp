#include "tolerance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace kerf::diff {

const char* to_string(ToleranceType type) {
  switch (type) {
    case ToleranceType::Absolute:
      return "absolute";
    case ToleranceType::Relative:
      return "relative";
    case ToleranceType::Combined:
      return "combined";
    case ToleranceType::Ignore:
      return "ignore";
  }
  return "?";
}

double Tolerance::delta(double a, double b) const {
  if (type == ToleranceType::Ignore) return 0.0;
  if (std::isnan(a) || std::isnan(b)) return std::numeric_limits<double>::infinity();
  const double abs_a = std::fabs(a);
  const double abs_b = std::fabs(b);
  if (abs_a <= floor && abs_b <= floor) return 0.0;
  const double diff = std::fabs(a - b);
  const double larger = std::max(abs_a, abs_b);
  switch (type) {
    case ToleranceType::Absolute:
      return diff;
    // larger > 0 here unless floor < 0, which the parser rejects; guard anyway: 0/0 is no
    // difference.
    case ToleranceType::Relative:
      return larger > 0.0 ? diff / larger : 0.0;
    case ToleranceType::Combined:
      return diff / std::max(1.0, larger);
    case ToleranceType::Ignore:
      break;
  }
  return 0.0;
}

std::string Tolerance::describe() const {
  std::ostringstream text;
  text << to_string(type);
  if (type == ToleranceType::Ignore) return text.str();
  text << ' ' << value;
  if (floor > 0.0) text << " floor " << floor;
  return text.str();
}

}  // namespace kerf::diff
