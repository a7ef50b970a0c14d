#include "discretization/bond_filters.hpp"

#include "core/errors.hpp"
#include "core/param_spec.hpp"

#include <cmath>

namespace kerf {

namespace {

using V3 = std::array<double, 3>;

double dot(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
V3 cross(const V3& a, const V3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
V3 normalized(V3 a) {
  double n = std::sqrt(dot(a, a));
  return {a[0] / n, a[1] / n, a[2] / n};
}

// Where the segment xi->xj meets the plane through p with normal n: the point, or false when the
// segment lies on one side or (nearly) parallel to the plane (Peridigm's tolerances).
bool segment_meets_plane(const double* xi, const double* xj, const V3& p, const V3& n, double parallel_tol, V3& hit) {
  const V3 d = {xj[0] - xi[0], xj[1] - xi[1], xj[2] - xi[2]};
  const double denom = dot(n, d);
  if (std::fabs(denom) < parallel_tol) return false;
  const V3 w = {p[0] - xi[0], p[1] - xi[1], p[2] - xi[2]};
  const double s = dot(n, w) / denom;
  if (s < 0.0 || s > 1.0) return false;
  hit = {xi[0] + s * d[0], xi[1] + s * d[1], xi[2] + s * d[2]};
  return true;
}

V3 read_vec(const Teuchos::ParameterList& l, const std::string& prefix, const std::string& path) {
  return {get_double(l, prefix + "_X", path), get_double(l, prefix + "_Y", path), get_double(l, prefix + "_Z", path)};
}

ComponentSpec& add_vec(ComponentSpec& s, const std::string& prefix, const std::string& unit, const std::string& doc) {
  for (const char* c : {"_X", "_Y", "_Z"}) s.required_double(prefix + c, unit, doc);
  return s;
}

}  // namespace

RectangularPlaneFilter::RectangularPlaneFilter(V3 normal, V3 corner, V3 bottom, double bottom_length,
                                               double side_length)
    : n_(normalized(normal)), corner_(corner), u_(normalized(bottom)), a_(bottom_length), b_(side_length) {
  v_ = cross(u_, n_);  // the side edge runs along bottom x normal (Peridigm's convention)
}

bool RectangularPlaneFilter::cuts(const double* xi, const double* xj) const {
  V3 hit;
  if (!segment_meets_plane(xi, xj, corner_, n_, 1e-14, hit)) return false;
  const V3 r = {hit[0] - corner_[0], hit[1] - corner_[1], hit[2] - corner_[2]};
  const double s = dot(r, u_), t = dot(r, v_);
  const double tol = 1e-15;
  return -tol < s && s / a_ < 1.0 + tol && -tol < t && t / b_ < 1.0 + tol;
}

DiskFilter::DiskFilter(V3 center, V3 normal, double radius) : c_(center), n_(normalized(normal)), r_(radius) {}

bool DiskFilter::cuts(const double* xi, const double* xj) const {
  V3 hit;
  if (!segment_meets_plane(xi, xj, c_, n_, 1e-15, hit)) return false;
  const V3 r = {hit[0] - c_[0], hit[1] - c_[1], hit[2] - c_[2]};
  return dot(r, r) < r_ * r_;
}

std::vector<std::unique_ptr<BondFilter>> make_bond_filters(Teuchos::ParameterList& list, const std::string& path) {
  std::vector<std::unique_ptr<BondFilter>> filters;
  for (auto it = list.begin(); it != list.end(); ++it) {
    const std::string name = list.name(it);
    const std::string fpath = join_path(path, name);
    if (!list.isSublist(name)) throw DeckError(fpath, "expected a parameter list describing one bond filter");
    Teuchos::ParameterList& f = list.sublist(name);
    const std::string type = get_string(f, "Type", fpath);
    if (type == "Rectangular_Plane") {
      ComponentSpec s("Rectangular_Plane", "a rectangle that cuts every bond crossing it");
      s.required_string("Type", "filter type");
      add_vec(s, "Normal", "", "normal of the plane");
      add_vec(s, "Lower_Left_Corner", "m", "a corner of the rectangle");
      add_vec(s, "Bottom_Unit_Vector", "", "direction of the rectangle's bottom edge from the corner");
      s.required_double("Bottom_Length", "m", "length of the bottom edge", 0.0, true)
          .required_double("Side_Length", "m", "length of the side edge (along normal x bottom)", 0.0, true)
          .optional_bool("Allow_Contact", false, "accepted for Peridigm decks (contact is not affected)");
      s.check(f, fpath);
      filters.push_back(std::make_unique<RectangularPlaneFilter>(
          read_vec(f, "Normal", fpath), read_vec(f, "Lower_Left_Corner", fpath), read_vec(f, "Bottom_Unit_Vector", fpath),
          get_double(f, "Bottom_Length", fpath), get_double(f, "Side_Length", fpath)));
    } else if (type == "Disk") {
      ComponentSpec s("Disk", "a disk that cuts every bond crossing it");
      s.required_string("Type", "filter type");
      add_vec(s, "Center", "m", "centre of the disk");
      add_vec(s, "Normal", "", "normal of the disk");
      s.required_double("Radius", "m", "radius of the disk", 0.0, true)
          .optional_bool("Allow_Contact", false, "accepted for Peridigm decks (contact is not affected)");
      s.check(f, fpath);
      filters.push_back(std::make_unique<DiskFilter>(read_vec(f, "Center", fpath), read_vec(f, "Normal", fpath),
                                                     get_double(f, "Radius", fpath)));
    } else {
      throw DeckError(join_path(fpath, "Type"), "unknown bond filter '" + type + "' (expected 'Rectangular_Plane' or 'Disk')" +
                                                    did_you_mean_hint(type, {"Rectangular_Plane", "Disk"}));
    }
  }
  return filters;
}

}  // namespace kerf
