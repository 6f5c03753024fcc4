#include <gtest/gtest.h>

#include <fullback/sdk/geom/angle.h>
#include <fullback/world/self_localizer.h>

#include "see_builder.h"

namespace fullback::world {
namespace {

using test::TruePose;

TEST(SelfLocalizer, ThreeFlagsWithoutALine) {
  TruePose p{{-10.3, 5.7}, 31.4, 0};
  protocol::SeeMessage see;
  test::add_landmarks(see, p, 120, 3);
  ASSERT_EQ(see.landmark_count, 3);
  ASSERT_EQ(see.line_count, 0);
  const SelfEstimate e = localize_self(see, +1, 0.01, SelfPrior{});
  ASSERT_TRUE(e.ok);
  EXPECT_EQ(e.landmarks_used, 3);
  EXPECT_LT(e.pos.dist(p.pos), 0.3);
  EXPECT_LT(angle_diff_deg(e.face, p.face()), 1.0);
}

TEST(SelfLocalizer, ManyFlagsAndALineAreAccurate) {
  double worst_pos = 0, worst_face = 0;
  for (int i = 0; i < 40; ++i) {
    TruePose p{{-45.0 + 2.3 * i, -30.0 + 1.55 * i}, -170.0 + 8.7 * i, (i % 5) * 10.0 - 20.0};
    const protocol::SeeMessage see = test::make_see(0, p);
    const SelfEstimate e = localize_self(see, +1, 0.01, SelfPrior{});
    ASSERT_TRUE(e.ok) << i;
    worst_pos = std::max(worst_pos, e.pos.dist(p.pos));
    worst_face = std::max(worst_face, angle_diff_deg(e.face, p.face()));
  }
  EXPECT_LT(worst_pos, 0.25);
  EXPECT_LT(worst_face, 0.6);
}

TEST(SelfLocalizer, RightSideIsMirroredIntoTheOwnTeamFrame) {
  TruePose p{{20.0, -12.0}, 150.0, -30.0};  // global
  const protocol::SeeMessage see = test::make_see(0, p);
  const SelfEstimate left = localize_self(see, +1, 0.01, SelfPrior{});
  const SelfEstimate right = localize_self(see, -1, 0.01, SelfPrior{});
  ASSERT_TRUE(left.ok);
  ASSERT_TRUE(right.ok);
  EXPECT_NEAR(right.pos.x, -left.pos.x, 1e-6);
  EXPECT_NEAR(right.pos.y, -left.pos.y, 1e-6);
  EXPECT_NEAR(angle_diff_deg(right.face, left.face + 180.0), 0.0, 1e-6);
  EXPECT_LT(right.pos.dist({-20.0, 12.0}), 0.2);
}

TEST(SelfLocalizer, AgreeingPriorIsFusedAndATeleportIsNot) {
  TruePose p{{5.0, 5.0}, 10.0, 0.0};
  const protocol::SeeMessage see = test::make_see(0, p);
  SelfPrior near;
  near.has_pos = true;
  near.pos = p.pos + Vec2{0.01, -0.01};
  near.pos_var = 0.0004;
  const SelfEstimate a = localize_self(see, +1, 0.01, near);
  ASSERT_TRUE(a.ok);
  EXPECT_TRUE(a.used_prior);
  EXPECT_LT(a.pos.dist(p.pos), 0.05);

  SelfPrior far = near;
  far.pos = {-30.0, 20.0};  // e.g. before a referee move
  const SelfEstimate b = localize_self(see, +1, 0.01, far);
  ASSERT_TRUE(b.ok);
  EXPECT_FALSE(b.used_prior);
  EXPECT_LT(b.pos.dist(p.pos), 0.25);
}

TEST(SelfLocalizer, OneLandmarkIsNotEnough) {
  TruePose p{{0, 0}, 0, 0};
  protocol::SeeMessage see;
  test::add_landmarks(see, p, 120, 1);
  EXPECT_FALSE(localize_self(see, +1, 0.01, SelfPrior{}).ok);
  EXPECT_FALSE(localize_self(protocol::SeeMessage{}, +1, 0.01, SelfPrior{}).ok);
}

}  // namespace
}  // namespace fullback::world
