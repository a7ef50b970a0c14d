#pragma once
// Signed distance to analytic rigid tools: negative inside, with the outward unit normal of the
// nearest surface point. Plain functions, no allocation (tests/tool_shapes_test.cpp).
//
// Tools are built from three pieces:
//  - a convex polygon in a 2D frame, optionally with rounded corners (every edge moved inward by
//    the radius, then the distance reduced by it: an exact rounded polygon);
//  - revolved about an axis (coordinates r = distance from the axis, h = along the axis): discs,
//    cylinders;
//  - extruded along an axis (a wedge tool's cross-section);
// and the sphere and half space, which are direct.
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace kerf::tool {

using Vec3 = std::array<double, 3>;
inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 add(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3 scale(const Vec3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }

// A convex polygon, vertices counter-clockwise, with corner radius `round` (0: sharp).
struct Profile {
  std::vector<std::array<double, 2>> vertex;  // the polygon moved inward by `round`
  double round = 0;

  // Builds from the sharp polygon: each edge moved inward by `radius`, the new vertices where
  // neighbouring moved edges meet. Valid while the radius is smaller than the polygon's inradius.
  static Profile convex(const std::vector<std::array<double, 2>>& sharp, double radius) {
    Profile p;
    p.round = radius;
    const size_t n = sharp.size();
    if (radius == 0) {
      p.vertex = sharp;
      return p;
    }
    // Edge k from sharp[k] to sharp[k+1]; inward normal of a counter-clockwise polygon: (-dy, dx).
    std::vector<std::array<double, 3>> line(n);  // a x + b y = c, (a, b) inward unit normal
    for (size_t k = 0; k < n; ++k) {
      const auto& a = sharp[k];
      const auto& b = sharp[(k + 1) % n];
      const double dx = b[0] - a[0], dy = b[1] - a[1], l = std::hypot(dx, dy);
      const double nx = -dy / l, ny = dx / l;
      line[k] = {nx, ny, nx * a[0] + ny * a[1] + radius};
    }
    for (size_t k = 0; k < n; ++k) {
      const auto& l1 = line[(k + n - 1) % n];
      const auto& l2 = line[k];
      const double det = l1[0] * l2[1] - l1[1] * l2[0];
      p.vertex.push_back({(l1[2] * l2[1] - l1[1] * l2[2]) / det, (l1[0] * l2[2] - l1[2] * l2[0]) / det});
    }
    return p;
  }

  // Signed distance of (u, v) and the outward normal there.
  double distance(double u, double v, double& nu, double& nv) const {
    const size_t n = vertex.size();
    double best = INFINITY, inside_max = -INFINITY;
    double bu = 0, bv = 0, iu = 0, iv = 0;
    bool inside = true;
    for (size_t k = 0; k < n; ++k) {
      const auto& a = vertex[k];
      const auto& b = vertex[(k + 1) % n];
      const double ex = b[0] - a[0], ey = b[1] - a[1], l2 = ex * ex + ey * ey;
      const double t = std::clamp(((u - a[0]) * ex + (v - a[1]) * ey) / l2, 0.0, 1.0);
      const double cu = a[0] + t * ex - u, cv = a[1] + t * ey - v, d = std::hypot(cu, cv);
      if (d < best) best = d, bu = -cu, bv = -cv;  // from the nearest point towards (u, v)
      const double l = std::sqrt(l2), onx = ey / l, ony = -ex / l;  // outward normal of the edge
      const double side = (u - a[0]) * onx + (v - a[1]) * ony;
      if (side > 0) inside = false;
      if (side > inside_max) inside_max = side, iu = onx, iv = ony;
    }
    if (inside) {  // nearest edge's outward normal; the distance is -(distance to it)
      nu = iu, nv = iv;
      return inside_max - round;
    }
    const double l = std::hypot(bu, bv);
    nu = l > 0 ? bu / l : 0, nv = l > 0 ? bv / l : 0;
    return best - round;
  }
};

// A unit vector perpendicular to `a`.
inline Vec3 perpendicular(const Vec3& a) {
  const Vec3 t = std::fabs(a[0]) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  const Vec3 p = cross(a, t);
  return scale(p, 1.0 / norm(p));
}

// Body of revolution about the unit axis `a` through the origin: profile in (r, h), r >= 0.
inline double revolved(const Profile& prof, const Vec3& a, const Vec3& p, Vec3& normal) {
  const double h = dot(p, a);
  const Vec3 radial = sub(p, scale(a, h));
  double r = norm(radial);
  const Vec3 er = r > 1e-300 ? scale(radial, 1.0 / r) : perpendicular(a);
  double nr, nh;
  const double d = prof.distance(r, h, nr, nh);
  normal = {er[0] * nr + a[0] * nh, er[1] * nr + a[1] * nh, er[2] * nr + a[2] * nh};
  return d;
}

// Prism along the unit axis `a` (infinite): profile in (u, v) = (p.e1, p.e2), e2 = a x e1.
inline double extruded(const Profile& prof, const Vec3& e1, const Vec3& e2, const Vec3& p, Vec3& normal) {
  double nu, nv;
  const double d = prof.distance(dot(p, e1), dot(p, e2), nu, nv);
  normal = {e1[0] * nu + e2[0] * nv, e1[1] * nu + e2[1] * nv, e1[2] * nu + e2[2] * nv};
  return d;
}

inline double sphere(double radius, const Vec3& p, Vec3& normal) {
  const double r = norm(p);
  normal = r > 1e-300 ? scale(p, 1.0 / r) : Vec3{0, 0, 1};
  return r - radius;
}

// Half space {p . n <= 0} (the tool fills the side against its outward normal n).
inline double half_space(const Vec3& n, const Vec3& p, Vec3& normal) {
  normal = n;
  return dot(p, n);
}

// The profiles of the named tools.
// Disc cutter (radius R, tip width w, edge half-angle alpha): a rim of width w at r = R, flanks
// opening at alpha down to r = R - depth, a hub below. V profile: w = 0.
inline Profile disc_profile(double radius, double tip_width, double edge_angle, double flank_depth, double tip_radius) {
  const double half = 0.5 * tip_width, hub = half + flank_depth * std::tan(0.5 * edge_angle);
  std::vector<std::array<double, 2>> poly = {{0, -hub}, {radius - flank_depth, -hub}, {radius, -half}};
  if (half > 0) poly.push_back({radius, half});
  poly.push_back({radius - flank_depth, hub});
  poly.push_back({0, hub});
  return Profile::convex(poly, tip_radius);
}

// Cylinder of radius R and length L (flat ends).
inline Profile cylinder_profile(double radius, double length) {
  return Profile::convex({{0, -0.5 * length}, {radius, -0.5 * length}, {radius, 0.5 * length}, {0, 0.5 * length}}, 0);
}

// Orthogonal-cutting wedge in (u, v): tip at the origin, cutting towards -u into material below
// v = 0 ... the rake face rises from the tip leaning back by the rake angle, the clearance face
// runs back (+u) rising by the clearance angle; height H above the tip, length L behind it.
inline Profile wedge_profile(double rake_angle, double clearance_angle, double height, double length, double edge_radius) {
  const double back = length, top = height;
  std::vector<std::array<double, 2>> poly = {{0, 0},
                                             {back, back * std::tan(clearance_angle)},
                                             {back, top},
                                             {top * std::tan(rake_angle), top}};
  return Profile::convex(poly, edge_radius);
}

}  // namespace kerf::tool
