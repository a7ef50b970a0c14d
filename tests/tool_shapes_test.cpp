// Signed distances of the analytic tools (contact/tool_shapes.hpp) against hand-computed values.
#include "contact/tool_shapes.hpp"

#include <gtest/gtest.h>

using kerf::tool::Vec3;

TEST(ToolShapes, SphereAndHalfSpace) {
  Vec3 n;
  EXPECT_DOUBLE_EQ(kerf::tool::sphere(1.0, {0, 0, 0.25}, n), -0.75);
  EXPECT_DOUBLE_EQ(n[2], 1.0);
  EXPECT_DOUBLE_EQ(kerf::tool::sphere(1.0, {3, 4, 0}, n), 4.0);
  EXPECT_DOUBLE_EQ(kerf::tool::half_space({0, 0, 1}, {1, 2, -0.5}, n), -0.5);
}

TEST(ToolShapes, PolygonInsideOutsideAndRounded) {
  const auto square = kerf::tool::Profile::convex({{0, 0}, {2, 0}, {2, 2}, {0, 2}}, 0);
  double nu, nv;
  EXPECT_DOUBLE_EQ(square.distance(1, 0.5, nu, nv), -0.5);  // nearest edge: the bottom
  EXPECT_DOUBLE_EQ(nv, -1.0);
  EXPECT_DOUBLE_EQ(square.distance(3, 1, nu, nv), 1.0);
  EXPECT_DOUBLE_EQ(nu, 1.0);
  EXPECT_NEAR(square.distance(3, 3, nu, nv), std::sqrt(2.0), 1e-15);  // beyond a corner
  // Rounded by 0.5: the same faces, corners on circles of radius 0.5 about (0.5, 0.5) ...
  const auto rounded = kerf::tool::Profile::convex({{0, 0}, {2, 0}, {2, 2}, {0, 2}}, 0.5);
  EXPECT_NEAR(rounded.distance(1, -1, nu, nv), 1.0, 1e-14);
  EXPECT_NEAR(rounded.distance(3, 3, nu, nv), std::hypot(1.5, 1.5) - 0.5, 1e-14);
  EXPECT_NEAR(rounded.distance(1, 1, nu, nv), -1.0, 1e-14);
}

TEST(ToolShapes, DiscCutterRimAndFlank) {
  // Radius 0.2, tip width 0.02, 20 degree flanks over a depth of 0.02; axis y.
  const auto disc = kerf::tool::disc_profile(0.2, 0.02, 20.0 * M_PI / 180.0, 0.02, 0.0);
  Vec3 n;
  const Vec3 axis{0, 1, 0};
  // 1 mm inside the rim, below the centre: distance -1 mm, normal straight down.
  EXPECT_NEAR(kerf::tool::revolved(disc, axis, {0, 0, -0.199}, n), -0.001, 1e-12);
  EXPECT_NEAR(n[2], -1.0, 1e-12);
  // 1 mm outside the rim: +1 mm.
  EXPECT_NEAR(kerf::tool::revolved(disc, axis, {0.201, 0, 0}, n), 0.001, 1e-12);
  // Beside the tip, beyond the rim's half width at the rim's radius: outside.
  EXPECT_GT(kerf::tool::revolved(disc, axis, {0, 0.011, -0.2}, n), 0.0);
}

TEST(ToolShapes, WedgeTipAndFaces) {
  // Rake 10 degrees, clearance 7 degrees, height and length 5 mm, sharp; axis z, cutting -x:
  // e1 = +x (behind the tip), e2 = z x e1 = +y.
  const auto wedge = kerf::tool::wedge_profile(10 * M_PI / 180, 7 * M_PI / 180, 0.005, 0.005, 0.0);
  Vec3 n;
  const Vec3 e1{1, 0, 0}, e2{0, 1, 0};
  EXPECT_GT(kerf::tool::extruded(wedge, e1, e2, {-0.0001, 0.001, 0}, n), 0.0);   // in front of the rake face
  EXPECT_LT(kerf::tool::extruded(wedge, e1, e2, {0.001, 0.001, 0}, n), 0.0);     // inside the tool
  EXPECT_NEAR(kerf::tool::extruded(wedge, e1, e2, {0, -0.001, 0}, n), 0.001, 1e-12);  // below the tip
}
