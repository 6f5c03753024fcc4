#include <gtest/gtest.h>

#include <fullback/sdk/geom/circle.h>
#include <fullback/sdk/geom/line.h>
#include <fullback/sdk/geom/rect.h>
#include <fullback/sdk/geom/sector.h>
#include <fullback/sdk/geom/segment.h>

namespace {

using namespace fullback;

TEST(Line2, DistanceProjectionIntersection) {
  const auto l = Line2::through({0, 0}, {10, 0});
  EXPECT_DOUBLE_EQ(l.signed_dist({3, 2}), 2.0);
  EXPECT_DOUBLE_EQ(l.signed_dist({3, -2}), -2.0);
  EXPECT_EQ(l.projection({3, 2}), Vec2(3, 0));
  const auto x = l.intersection(Line2::through({5, -5}, {5, 5}));
  ASSERT_TRUE(x);
  EXPECT_NEAR(x->x, 5.0, 1e-12);
  EXPECT_NEAR(x->y, 0.0, 1e-12);
  EXPECT_FALSE(l.intersection(Line2::through({0, 1}, {1, 1})));
}

TEST(Segment2, ClosestPointAndCrossing) {
  const Segment2 s{{0, 0}, {10, 0}};
  EXPECT_EQ(s.closest_point({-5, 3}), Vec2(0, 0));
  EXPECT_EQ(s.closest_point({4, 3}), Vec2(4, 0));
  EXPECT_DOUBLE_EQ(s.dist({12, 0}), 2.0);
  EXPECT_TRUE(s.intersection({{5, -1}, {5, 1}}));
  EXPECT_FALSE(s.intersection({{11, -1}, {11, 1}}));
}

TEST(Circle2, LineIntersectionInOrder) {
  const Circle2 c{{0, 0}, 2.0};
  const auto hit = c.intersection(Line2::through({-5, 0}, {5, 0}));
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->first.x, -2.0, 1e-12);
  EXPECT_NEAR(hit->second.x, 2.0, 1e-12);
  EXPECT_FALSE(c.intersection(Line2::through({-5, 3}, {5, 3})));
  EXPECT_TRUE(c.contains({1, 1}));
  EXPECT_FALSE(c.contains({2, 1}));
}

TEST(Sector2, ContainsAcrossTheBackDirection) {
  const auto view = Sector2::around({0, 0}, 0, 10, 180, 60);  // facing -x, 60 degrees wide
  EXPECT_TRUE(view.contains({-5, 0}));
  EXPECT_TRUE(view.contains({-5, 2}));
  EXPECT_FALSE(view.contains({-5, 4}));  // 38.7 degrees off
  EXPECT_FALSE(view.contains({5, 0}));
  EXPECT_FALSE(view.contains({-11, 0}));
}

TEST(Rect2, ContainsAndClamp) {
  const Rect2 pitch = pitch_rect();
  EXPECT_TRUE(pitch.contains({52.5, 34}));
  EXPECT_FALSE(pitch.contains({53, 0}));
  EXPECT_EQ(pitch.clamp({60, -40}), Vec2(52.5, -34));
  EXPECT_EQ(Rect2::from_center({0, 0}, 10, 4).max, Vec2(5, 2));
}

}  // namespace
