#pragma once
// Bond filters (Peridigm's "Bond Filters" list): geometric surfaces that cut the bonds crossing
// them, for pre-cracks. A bond x_i -> x_j is cut when the segment between them meets the surface.
#include <Teuchos_ParameterList.hpp>

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace kerf {

class BondFilter {
 public:
  virtual ~BondFilter() = default;
  virtual bool cuts(const double* xi, const double* xj) const = 0;
};

// Reads every filter of a "Bond Filters" list (checking its parameters).
std::vector<std::unique_ptr<BondFilter>> make_bond_filters(Teuchos::ParameterList& list, const std::string& path);

// Plane filter: the rectangle spanned from `corner` by `bottom` (Bottom_Length) and bottom x normal (Side_Length).
class RectangularPlaneFilter : public BondFilter {
 public:
  RectangularPlaneFilter(std::array<double, 3> normal, std::array<double, 3> corner, std::array<double, 3> bottom,
                         double bottom_length, double side_length);
  bool cuts(const double* xi, const double* xj) const override;

 private:
  std::array<double, 3> n_, corner_, u_, v_;
  double a_, b_;
};

class DiskFilter : public BondFilter {
 public:
  DiskFilter(std::array<double, 3> center, std::array<double, 3> normal, double radius);
  bool cuts(const double* xi, const double* xj) const override;

 private:
  std::array<double, 3> c_, n_;
  double r_;
};

}  // namespace kerf
