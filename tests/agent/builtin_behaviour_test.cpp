#include <fullback/agent/builtin_behaviour.h>
#include <fullback/agent/home_formation.h>

#include <cmath>

#include <gtest/gtest.h>

#include <fullback/sdk/geom/angle.h>

using namespace fullback;
using fullback::agent::BuiltinBehaviour;

namespace {

struct Scene {
  GameParams params;
  WorldState wm;
  Scene(int unum, PlayMode mode, Vec2 self_pos, Vec2 ball_pos) {
    wm.valid = true;
    wm.time = 100;
    wm.play_mode = mode;
    wm.params = &params;
    wm.self.side = Side::Left;
    wm.self.unum = unum;
    wm.self.goalie = unum == 1;
    wm.self.pos = self_pos;
    wm.self.pos_count = 0;
    wm.self.body = 0;
    wm.ball.pos = ball_pos;
    wm.ball.pos_count = 0;
    wm.ball.vel_count = 0;
    wm.self.ball_dist = self_pos.dist(ball_pos);
    wm.self.kickable = wm.self.ball_dist < 1.0;
  }
  void add(Side side, int unum, Vec2 pos) {
    PlayerInfo& p = wm.players[wm.player_count++];
    p.side = side;
    p.unum = unum;
    p.pos = pos;
    p.pos_count = 0;
  }
  CommandSet decide(BuiltinBehaviour& b) {
    CommandSet out;
    b.decide(agent::DecisionInput{wm, nullptr, 50.0}, out);
    return out;
  }
};

/// Direction in which a dash or turn takes the player, in global degrees.
double heading_after(const WorldState& wm, const CommandSet& c) {
  if (const auto* t = std::get_if<Turn>(&c.body)) return normalize_deg(wm.self.body + t->moment);
  return wm.self.body;
}

}  // namespace

TEST(HomeFormation, KickOffPositionsStayInOurHalfAndOutOfTheCircle) {
  for (int u = 1; u <= 11; ++u) {
    for (bool ours : {true, false}) {
      const Vec2 p = agent::kick_off_position(u, ours);
      EXPECT_LT(p.x, -0.3) << u;
      if (!ours) {
        EXPECT_GT(p.length(), 9.15) << u;
      }
    }
  }
  EXPECT_LT(agent::kick_off_position(10, true).length(), 1.0);  // the kicker stands at the ball
}

TEST(HomeFormation, PlayPositionsFollowTheBall) {
  for (int u = 2; u <= 11; ++u) {
    const Vec2 back = agent::play_position(u, {-30, 0});
    const Vec2 front = agent::play_position(u, {30, 0});
    EXPECT_GT(front.x, back.x) << u;
    EXPECT_LE(std::fabs(front.y), 31.0);
  }
}

TEST(BuiltinBehaviour, MovesToKickOffPositionBeforeKickOff) {
  Scene s(10, PlayMode::BeforeKickOff, {-20, -37}, {0, 0});
  s.wm.time = 0;
  BuiltinBehaviour b;
  const CommandSet c = s.decide(b);
  ASSERT_TRUE(std::holds_alternative<Move>(c.body));
  const auto m = std::get<Move>(c.body);
  const Vec2 want = agent::kick_off_position(10, true);  // left kicks off first
  EXPECT_DOUBLE_EQ(m.x, want.x);
  EXPECT_DOUBLE_EQ(m.y, want.y);
}

TEST(BuiltinBehaviour, RightSideWaitsOutsideTheCircleAtTheStart) {
  Scene s(10, PlayMode::BeforeKickOff, {20, -37}, {0, 0});
  s.wm.time = 0;
  s.wm.self.side = Side::Right;
  BuiltinBehaviour b;
  const auto m = std::get<Move>(s.decide(b).body);
  EXPECT_GT(Vec2(m.x, m.y).length(), 9.15);
}

TEST(BuiltinBehaviour, ShootsWhenKickableNearTheGoal) {
  Scene s(9, PlayMode::PlayOn, {40, 5}, {40.5, 5});
  BuiltinBehaviour b;
  const CommandSet c = s.decide(b);
  ASSERT_TRUE(std::holds_alternative<Kick>(c.body));
  const Kick k = std::get<Kick>(c.body);
  EXPECT_GT(k.power, 90);
  const double to_goal = (Vec2{52.5, 0} - s.wm.self.pos).dir_deg();
  EXPECT_LT(angle_diff_deg(s.wm.self.body + k.dir, to_goal), 25.0);
}

TEST(BuiltinBehaviour, DribblesForwardWhenFar) {
  Scene s(7, PlayMode::PlayOn, {-20, 0}, {-19.5, 0});
  BuiltinBehaviour b;
  const CommandSet c = s.decide(b);
  ASSERT_TRUE(std::holds_alternative<Kick>(c.body));
  const Kick k = std::get<Kick>(c.body);
  EXPECT_LT(k.power, 80);  // a dribble, not a long kick
  EXPECT_LT(std::fabs(normalize_deg(s.wm.self.body + k.dir)), 45.0);
}

TEST(BuiltinBehaviour, NearestPlayerChasesTheBall) {
  Scene s(7, PlayMode::PlayOn, {0, 0}, {10, 10});
  s.add(Side::Left, 8, {30, 20});
  s.add(Side::Right, 4, {11, 10});
  BuiltinBehaviour b;
  const CommandSet c = s.decide(b);
  ASSERT_TRUE(c.has_body());
  EXPECT_LT(angle_diff_deg(heading_after(s.wm, c), 45.0), 15.0);  // turns towards the ball
}

TEST(BuiltinBehaviour, OthersKeepTheirPosition) {
  Scene s(2, PlayMode::PlayOn, {-30, -18}, {20, 20});
  s.add(Side::Left, 9, {18, 18});  // much nearer to the ball
  BuiltinBehaviour b;
  const CommandSet c = s.decide(b);
  const Vec2 home = agent::play_position(2, s.wm.ball.pos);
  const double to_home = (home - s.wm.self.pos).dir_deg();
  EXPECT_LT(angle_diff_deg(heading_after(s.wm, c), to_home), 20.0);
}

TEST(BuiltinBehaviour, GoalieCatchesInItsArea) {
  Scene s(1, PlayMode::PlayOn, {-50, 0}, {-49.2, 0.5});
  BuiltinBehaviour b;
  const CommandSet c = s.decide(b);
  ASSERT_TRUE(std::holds_alternative<Catch>(c.body));
  EXPECT_NEAR(std::get<Catch>(c.body).dir, (Vec2{0.8, 0.5}).dir_deg(), 1e-9);
  // Within catch_ban_cycle it does not try again.
  const CommandSet again = s.decide(b);
  EXPECT_FALSE(std::holds_alternative<Catch>(again.body));
}

TEST(BuiltinBehaviour, GoalieStaysHomeWhenTheBallIsFar) {
  Scene s(1, PlayMode::PlayOn, {-30, 10}, {20, 0});
  s.wm.self.body = 180;
  BuiltinBehaviour b;
  const CommandSet c = s.decide(b);
  ASSERT_TRUE(c.has_body());
  EXPECT_LT(angle_diff_deg(heading_after(s.wm, c), (Vec2{-50, 0} - s.wm.self.pos).dir_deg()), 25.0);
}

TEST(BuiltinBehaviour, KeepsDistanceAtTheirSetPlay) {
  Scene s(10, PlayMode::FreeKick_r, {5, 0}, {6, 0});
  s.wm.self.kickable = false;
  BuiltinBehaviour b;
  const CommandSet c = s.decide(b);
  EXPECT_FALSE(std::holds_alternative<Kick>(c.body));
  ASSERT_TRUE(c.has_body());
  // Moves straight away from the ball, out of the 9.15 m circle.
  EXPECT_LT(angle_diff_deg(heading_after(s.wm, c), 180.0), 20.0);
}

TEST(BuiltinBehaviour, NearestTakesOurSetPlayOnce) {
  Scene s(6, PlayMode::KickIn_l, {10, -33}, {10.5, -33.5});
  s.add(Side::Left, 7, {0, 0});
  BuiltinBehaviour b;
  const CommandSet c = s.decide(b);
  ASSERT_TRUE(std::holds_alternative<Kick>(c.body));
  // After the kick, in play_on, it leaves the ball alone for a while (free kick fault).
  s.wm.play_mode = PlayMode::PlayOn;
  s.wm.time += 1;
  EXPECT_FALSE(std::holds_alternative<Kick>(s.decide(b).body));
}

TEST(BuiltinBehaviour, LooksAtTheBallAndSearchesWhenLost) {
  Scene s(7, PlayMode::PlayOn, {0, 0}, {0, 20});
  s.add(Side::Left, 8, {0, 19});
  BuiltinBehaviour b;
  CommandSet c = s.decide(b);
  ASSERT_TRUE(c.turn_neck);
  // Wherever the body turns, body + neck after this cycle faces the ball (at +90).
  const double head_next = heading_after(s.wm, c) + s.wm.self.neck + c.turn_neck->moment;
  EXPECT_LT(angle_diff_deg(head_next, 90.0), 30.0);
  s.wm.ball.pos_count = 30;
  c = s.decide(b);
  ASSERT_TRUE(c.change_view);
  EXPECT_EQ(c.change_view->width, ViewWidth::Wide);
}

TEST(BuiltinBehaviour, InvalidWorldOnlyLooksAround) {
  Scene s(7, PlayMode::PlayOn, {0, 0}, {0, 20});
  s.wm.valid = false;
  BuiltinBehaviour b;
  const CommandSet c = s.decide(b);
  EXPECT_FALSE(c.has_body());
  EXPECT_TRUE(c.turn_neck);
}

TEST(BuiltinBehaviour, PassesForwardWhenPressed) {
  Scene s(7, PlayMode::PlayOn, {-10, 0}, {-9.5, 0});
  s.add(Side::Right, 5, {-8.0, 1.0});   // pressing
  s.add(Side::Left, 10, {5, -10});      // free, further forward
  s.add(Side::Left, 6, {-20, 10});      // behind: not chosen
  BuiltinBehaviour b;
  const CommandSet c = s.decide(b);
  ASSERT_TRUE(std::holds_alternative<Kick>(c.body));
  const Kick k = std::get<Kick>(c.body);
  const double to_mate = (Vec2{5, -10} - s.wm.ball.pos).dir_deg();
  EXPECT_LT(angle_diff_deg(s.wm.self.body + k.dir, to_mate), 20.0);
}

TEST(BuiltinBehaviour, NoPassThroughAnOpponent) {
  Scene s(7, PlayMode::PlayOn, {-10, 0}, {-9.5, 0});
  s.add(Side::Right, 5, {-8.0, 1.0});
  s.add(Side::Left, 10, {10, 0});
  s.add(Side::Right, 6, {0, 0});        // on the lane
  BuiltinBehaviour b;
  const CommandSet c = s.decide(b);
  ASSERT_TRUE(std::holds_alternative<Kick>(c.body));
  EXPECT_LT(std::get<Kick>(c.body).power, 80);  // a dribble instead of the pass
}
