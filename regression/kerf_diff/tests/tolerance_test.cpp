#include "tolerance.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace kerf::diff {
namespace {

TEST(Tolerance, AbsoluteIsThePlainDifference) {
  const Tolerance tolerance{ToleranceType::Absolute, 1.0e-9, 0.0};
  EXPECT_NEAR(tolerance.delta(1.0, 1.0 + 2.0e-9), 2.0e-9, 1.0e-15);
  EXPECT_TRUE(tolerance.exceeded(1.0, 1.0 + 2.0e-9));
  EXPECT_FALSE(tolerance.exceeded(1.0, 1.0 + 0.5e-9));
}

TEST(Tolerance, RelativeDividesByTheLargerMagnitude) {
  const Tolerance tolerance{ToleranceType::Relative, 1.0e-2, 0.0};
  EXPECT_DOUBLE_EQ(tolerance.delta(100.0, -101.0), 201.0 / 101.0);
  EXPECT_DOUBLE_EQ(tolerance.delta(100.0, 101.0), 1.0 / 101.0);
  EXPECT_FALSE(tolerance.exceeded(100.0, 100.5));
  EXPECT_EQ(tolerance.delta(0.0, 0.0), 0.0);  // no 0/0
}

TEST(Tolerance, ValuesInsideTheFloorAreEqual) {
  const Tolerance tolerance{ToleranceType::Relative, 1.0e-6, 1.0e-10};
  EXPECT_EQ(tolerance.delta(1.0e-11, -5.0e-11), 0.0);
  EXPECT_EQ(tolerance.delta(1.0e-10, 0.0), 0.0);  // "below" includes the floor itself
  // One value above the floor: compared as usual.
  EXPECT_TRUE(tolerance.exceeded(1.0e-11, 2.0e-10));
}

TEST(Tolerance, CombinedIsAbsoluteBelowOneAndRelativeAbove) {
  const Tolerance tolerance{ToleranceType::Combined, 1.0e-6, 0.0};
  EXPECT_NEAR(tolerance.delta(0.5, 0.5 + 1.0e-7), 1.0e-7, 1.0e-15);
  EXPECT_NEAR(tolerance.delta(1000.0, 1000.1), 0.1 / 1000.1, 1.0e-15);
}

TEST(Tolerance, NanAlwaysDiffersAndIgnoreNever) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Tolerance absolute{ToleranceType::Absolute, 1.0, 0.0};
  EXPECT_TRUE(absolute.exceeded(nan, 0.0));
  EXPECT_TRUE(absolute.exceeded(nan, nan));
  EXPECT_TRUE(std::isinf(absolute.delta(0.0, nan)));
  const Tolerance ignore{ToleranceType::Ignore, 0.0, 0.0};
  EXPECT_FALSE(ignore.exceeded(nan, 1.0e30));
}

TEST(Tolerance, DescribesItself) {
  EXPECT_EQ((Tolerance{ToleranceType::Absolute, 1.0e-9, 0.0}.describe()), "absolute 1e-09");
  EXPECT_EQ((Tolerance{ToleranceType::Relative, 1.0e-6, 1.0e-12}.describe()),
            "relative 1e-06 floor 1e-12");
  EXPECT_EQ((Tolerance{ToleranceType::Ignore, 0.0, 0.0}.describe()), "ignore");
}

}  // namespace
}  // namespace kerf::diff
