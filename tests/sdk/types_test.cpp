#include <fullback/sdk/types.h>

#include <gtest/gtest.h>

namespace fullback {
namespace {

TEST(PlayMode, RoundTripsEveryName) {
  for (int i = 0; i < static_cast<int>(PlayMode::Count_); ++i) {
    const auto m = static_cast<PlayMode>(i);
    ASSERT_EQ(parse_play_mode(play_mode_name(m)), m) << play_mode_name(m);
  }
  EXPECT_FALSE(parse_play_mode("play_off").has_value());
}

TEST(PlayMode, SideOfSetPlays) {
  EXPECT_EQ(play_mode_side(PlayMode::KickIn_l), Side::Left);
  EXPECT_EQ(play_mode_side(PlayMode::CatchFault_r), Side::Right);
  EXPECT_EQ(play_mode_side(PlayMode::PlayOn), Side::Neutral);
  EXPECT_EQ(play_mode_side(PlayMode::DropBall), Side::Neutral);
}

TEST(ViewWidth, AnglesAndPeriods) {
  EXPECT_DOUBLE_EQ(visible_angle_deg(ViewWidth::Narrow), 60.0);
  EXPECT_DOUBLE_EQ(visible_angle_deg(ViewWidth::Wide), 180.0);
  EXPECT_EQ(see_period_cycles(ViewWidth::Normal), 2);
  EXPECT_EQ(parse_view_width("wide"), ViewWidth::Wide);
  EXPECT_FALSE(parse_view_width("huge").has_value());
}

}  // namespace
}  // namespace fullback
