#include <gtest/gtest.h>

#include <fullback/testkit/scenario.h>

namespace {

using namespace fullback;
using testkit::Scenario;

TEST(WorldView, TeammatesOpponentsAndLookups) {
  const auto s = Scenario{}.self(6, {0, 0}).ball({10, 0})
                     .teammate(7, {8, 1}).teammate(8, {-20, 0})
                     .opponent(1, {50, 0}, true).opponent(4, {12, -1})
                     .unknown_player({30, 30});
  const WorldView w = s.view();
  EXPECT_EQ(w.teammate_count(), 2);
  EXPECT_EQ(w.opponent_count(), 2);
  EXPECT_EQ(w.unknown_players().size(), 1);
  ASSERT_NE(w.teammate(8), nullptr);
  EXPECT_EQ(w.teammate(8)->pos, Vec2(-20, 0));
  EXPECT_EQ(w.teammate(1), nullptr);
  EXPECT_EQ(w.opponent(1), w.their_goalie());
  double d = 0;
  EXPECT_EQ(w.nearest_teammate_to({10, 0}, &d)->unum, 7);
  EXPECT_NEAR(d, std::hypot(2.0, 1.0), 1e-12);
  EXPECT_EQ(w.nearest_opponent_to({10, 0})->unum, 4);
  EXPECT_FALSE(w.self_nearest_to_ball()) << "teammate 7 is closer";
  int n = 0;
  for (const PlayerInfo& p : w.opponents()) n += p.side == Side::Right ? 1 : 0;
  EXPECT_EQ(n, 2);
}

TEST(WorldView, AtBallMeansWithinTheKickableAreaPlusSlack) {
  // Type 0: kickable area 0.3 + 0.085 + 0.7 = 1.085 m.
  const auto s = Scenario{}.self(6, {0, 0}).ball({10, 0}).teammate(7, {11.0, 0}).opponent(4, {11.2, 0});
  const WorldView w = s.view();
  EXPECT_TRUE(w.at_ball(*w.teammate(7)));
  EXPECT_FALSE(w.at_ball(*w.opponent(4)));
  EXPECT_TRUE(w.at_ball(*w.opponent(4), 0.2));
}

TEST(WorldView, SidesFollowSelfOnTheRight) {
  const auto s = Scenario{}.side(Side::Right).self(6, {0, 0}).teammate(7, {1, 1}).opponent(3, {2, 2});
  const WorldView w = s.view();
  EXPECT_EQ(w.our_side(), Side::Right);
  ASSERT_NE(w.teammate(7), nullptr);
  EXPECT_EQ(w.teammate(7)->side, Side::Right);
  EXPECT_EQ(w.opponent(3)->side, Side::Left);
}

TEST(WorldView, PlayModeHelpers) {
  auto s = Scenario{}.side(Side::Right).play_mode(PlayMode::KickOff_r);
  EXPECT_TRUE(s.view().is_our_kick_off());
  EXPECT_TRUE(s.view().is_our_set_play());
  s.play_mode(PlayMode::CornerKick_l);
  EXPECT_TRUE(s.view().is_their_set_play());
  EXPECT_FALSE(s.view().is_our_set_play());
  s.play_mode(PlayMode::Offside_l);  // left was offside: right (we) restart
  EXPECT_TRUE(s.view().is_our_set_play());
  s.play_mode(PlayMode::PlayOn);
  EXPECT_FALSE(s.view().is_our_set_play());
  EXPECT_FALSE(s.view().is_their_set_play());
  EXPECT_TRUE(s.view().is_play_on());
}

TEST(WorldView, SourceAndParams) {
  auto s = Scenario{}.source(WorldSource::Fullstate);
  s.game_params().server.ball_speed_max = 2.5;
  const WorldView w = s.view();
  EXPECT_TRUE(w.is_fullstate());
  EXPECT_DOUBLE_EQ(w.server_params().ball_speed_max, 2.5);
  EXPECT_NEAR(w.self_type().kickable_area(), 1.085, 1e-12);
  WorldState bare;
  EXPECT_DOUBLE_EQ(WorldView(bare).server_params().ball_speed_max, 3.0) << "defaults without params";
}

}  // namespace
