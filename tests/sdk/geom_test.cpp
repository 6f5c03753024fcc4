#include <fullback/sdk/geom/angle.h>
#include <fullback/sdk/geom/vector2.h>

#include <gtest/gtest.h>

namespace fullback {
namespace {

TEST(Angle, NormalizesIntoHalfOpenRange) {
  EXPECT_DOUBLE_EQ(normalize_deg(190.0), -170.0);
  EXPECT_DOUBLE_EQ(normalize_deg(-190.0), 170.0);
  EXPECT_DOUBLE_EQ(normalize_deg(180.0), -180.0);
  EXPECT_DOUBLE_EQ(normalize_deg(720.0 + 45.0), 45.0);
  EXPECT_DOUBLE_EQ(angle_diff_deg(170.0, -170.0), 20.0);
}

TEST(Vec2, PolarAndDirectionAgree) {
  const Vec2 v = Vec2::polar(2.0, 90.0);
  EXPECT_NEAR(v.x, 0.0, 1e-12);
  EXPECT_NEAR(v.y, 2.0, 1e-12);
  EXPECT_NEAR(v.dir_deg(), 90.0, 1e-12);
  EXPECT_DOUBLE_EQ(Vec2{}.dir_deg(), 0.0);
  EXPECT_NEAR(Vec2(1, 0).rotated_deg(90).y, 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(Vec2(3, 4).length(), 5.0);
}

}  // namespace
}  // namespace fullback
