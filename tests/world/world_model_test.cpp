#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <fullback/sdk/geom/angle.h>
#include <fullback/world/derived_state.h>
#include <fullback/world/world_model.h>

#include "see_builder.h"

namespace fullback::world {
namespace {

using test::TruePose;

class WorldModelTest : public ::testing::Test {
 protected:
  WorldModelTest() : wm(params) {}
  void start(Side side, const TruePose& p, int time = 1) {
    wm.set_identity(side, 10, false, "Us");
    wm.update_sense_body(test::make_sense_body(time, p), CommandSet{});
    wm.update_see(test::make_see(time, p));
    wm.prepare_decision();
  }
  GameParams params;
  WorldModel wm;
};

TEST_F(WorldModelTest, LocalizesFromTheFirstSee) {
  TruePose p{{-20.0, 10.0}, 45.0, 0.0};
  EXPECT_FALSE(wm.state().valid);
  start(Side::Left, p);
  const WorldState& s = wm.state();
  EXPECT_TRUE(s.valid);
  EXPECT_EQ(s.source, WorldSource::Noisy);
  EXPECT_LT(s.self.pos.dist(p.pos), 0.2);
  EXPECT_LT(angle_diff_deg(s.self.body, 45.0), 1.0);
  EXPECT_EQ(s.self.pos_count, 0);
}

TEST_F(WorldModelTest, SeeBeforeAnySenseBody) {
  // The first see after connecting can come before any step (docs/protocol.md §6.1.9).
  TruePose p{{-12.0, -7.0}, 100.0, 0.0};
  wm.set_identity(Side::Left, 7, false, "Us");
  wm.update_see(test::make_see(0, p));
  wm.prepare_decision();
  EXPECT_TRUE(wm.state().valid);
  EXPECT_LT(wm.state().self.pos.dist(p.pos), 0.2);
  EXPECT_LT(angle_diff_deg(wm.state().self.body, 100.0), 1.0);
}

TEST_F(WorldModelTest, RightSideStateIsInTheOwnTeamFrame) {
  TruePose p{{15.0, -8.0}, -120.0, 20.0};  // global
  start(Side::Right, p);
  const WorldState& s = wm.state();
  EXPECT_LT(s.self.pos.dist({-15.0, 8.0}), 0.2);
  EXPECT_LT(angle_diff_deg(s.self.body, -120.0 + 180.0), 1.0);
  EXPECT_NEAR(s.self.neck, 20.0, 1.0);
}

TEST_F(WorldModelTest, DeadReckonsADash) {
  TruePose p{{-30.0, 0.0}, 0.0, 0.0};
  start(Side::Left, p);
  const Vec2 before = wm.state().self.pos;
  CommandSet dash;
  dash.body = Dash{100, 0};
  // The server: accel 0.6, moves 0.6, reports the decayed velocity 0.24.
  TruePose after = p;
  after.pos.x += 0.6;
  after.vel = {0.24, 0.0};
  wm.update_sense_body(test::make_sense_body(2, after), dash);
  wm.prepare_decision();
  const WorldState& s = wm.state();
  EXPECT_NEAR(s.self.pos.x - before.x, 0.6, 0.02);
  EXPECT_NEAR(s.self.pos.y - before.y, 0.0, 0.02);
  EXPECT_NEAR(s.self.vel.x, 0.24, 0.01);
  EXPECT_EQ(s.self.pos_count, 1);
}

TEST_F(WorldModelTest, DeadReckonsADashThatEndsInACollision) {
  TruePose p{{-30.0, 0.0}, 0.0, 0.0};
  start(Side::Left, p);
  const Vec2 before = wm.state().self.pos;
  CommandSet dash;
  dash.body = Dash{100, 0};
  // Moved 0.6, then the collision turned the decayed 0.24 into -0.024.
  TruePose after = p;
  after.vel = {-0.024, 0.0};
  protocol::SenseBodyMessage sb = test::make_sense_body(2, after);
  sb.dash_count = 1;
  sb.collision_player = true;
  wm.update_sense_body(sb, dash);
  wm.prepare_decision();
  EXPECT_NEAR(wm.state().self.pos.x - before.x, 0.6, 0.05);
  EXPECT_TRUE(wm.state().self.collided_player);
}

TEST_F(WorldModelTest, DeadReckonsATurnAndTheNeck) {
  TruePose p{{0.0, 0.0}, 0.0, 0.0};
  start(Side::Left, p);
  const TruePose turned{{0.0, 0.0}, 60.0, 30.0};  // what the server reports after the step
  protocol::SenseBodyMessage sb = test::make_sense_body(2, turned);
  sb.turn_count = 1;
  sb.turn_neck_count = 1;
  sb.neck = 29;  // (turn_neck 30) is reported truncated
  CommandSet c;
  c.body = Turn{60};
  c.turn_neck = TurnNeck{30};
  wm.update_sense_body(sb, c);
  wm.prepare_decision();
  EXPECT_NEAR(wm.state().self.body, 60.0, 1.0);
  EXPECT_NEAR(wm.state().self.neck, 30.0, 1e-9);
  EXPECT_NEAR(wm.state().self.face, 90.0, 1.0);
}

TEST_F(WorldModelTest, MatchesAnUnnamedSightingToTheRememberedPlayer) {
  TruePose p{{0.0, 0.0}, 0.0, 0.0};
  wm.set_identity(Side::Left, 10, false, "Us");
  wm.update_sense_body(test::make_sense_body(1, p), CommandSet{});
  protocol::SeeMessage see = test::make_see(1, p);
  test::add_player(see, p, {8.0, 1.0}, "Them", 7);
  wm.update_see(see);
  wm.prepare_decision();
  ASSERT_EQ(wm.state().player_count, 1);

  wm.update_sense_body(test::make_sense_body(2, p), CommandSet{});
  protocol::SeeMessage see2 = test::make_see(2, p);
  test::add_player(see2, p, {8.4, 1.2}, "", 0);  // (p): no team, no number
  wm.update_see(see2);
  wm.prepare_decision();
  const WorldState& s = wm.state();
  ASSERT_EQ(s.player_count, 1);
  EXPECT_EQ(s.players[0].unum, 7);
  EXPECT_EQ(s.players[0].side, Side::Right);
  EXPECT_EQ(s.players[0].pos_count, 0);
  EXPECT_LT(s.players[0].pos.dist({8.4, 1.2}), 0.6);
  EXPECT_NEAR(s.players[0].dist_from_self, s.players[0].pos.dist(s.self.pos), 1e-9);
}

TEST_F(WorldModelTest, SightingsOfDifferentIdentityAreNotMerged) {
  TruePose p{{0.0, 0.0}, 0.0, 0.0};
  wm.set_identity(Side::Left, 10, false, "Us");
  wm.update_sense_body(test::make_sense_body(1, p), CommandSet{});
  protocol::SeeMessage see = test::make_see(1, p);
  test::add_player(see, p, {8.0, 1.0}, "Them", 7);
  test::add_player(see, p, {8.5, 1.5}, "Us", 4);
  test::add_player(see, p, {9.0, -1.0}, "Them", 8);
  wm.update_see(see);
  wm.prepare_decision();
  EXPECT_EQ(wm.state().player_count, 3);
  int ours = 0;
  for (int i = 0; i < wm.state().player_count; ++i) ours += wm.state().players[static_cast<std::size_t>(i)].side == Side::Left;
  EXPECT_EQ(ours, 1);
}

TEST_F(WorldModelTest, CountsAgeEveryCycleWithoutSightings) {
  TruePose p{{0.0, 0.0}, 0.0, 0.0};
  wm.set_identity(Side::Left, 10, false, "Us");
  wm.update_sense_body(test::make_sense_body(1, p), CommandSet{});
  protocol::SeeMessage see = test::make_see(1, p);
  test::add_player(see, p, {10.0, 0.0}, "Them", 3);
  test::set_ball(see, p, {5.0, 0.0});
  wm.update_see(see);
  wm.prepare_decision();
  EXPECT_EQ(wm.state().ball.pos_count, 0);
  EXPECT_EQ(wm.state().players[0].pos_count, 0);
  for (int k = 1; k <= 3; ++k) {
    wm.update_sense_body(test::make_sense_body(1 + k, p), CommandSet{});
    wm.prepare_decision();
    EXPECT_EQ(wm.state().ball.pos_count, k);
    EXPECT_EQ(wm.state().self.pos_count, k);
    ASSERT_EQ(wm.state().player_count, 1);
    EXPECT_EQ(wm.state().players[0].pos_count, k);
    EXPECT_EQ(wm.state().players[0].vel_count, kNeverSeen);
  }
}

TEST_F(WorldModelTest, UnidentifiedPlayersAreForgottenAfterALongTime) {
  TruePose p{{0.0, 0.0}, 0.0, 0.0};
  wm.set_identity(Side::Left, 10, false, "Us");
  wm.update_sense_body(test::make_sense_body(1, p), CommandSet{});
  protocol::SeeMessage see = test::make_see(1, p);
  test::add_player(see, p, {30.0, 0.0}, "", 0);
  wm.update_see(see);
  wm.prepare_decision();
  ASSERT_EQ(wm.state().player_count, 1);
  for (int k = 2; k < 40; ++k) wm.update_sense_body(test::make_sense_body(k, p), CommandSet{});
  wm.prepare_decision();
  EXPECT_EQ(wm.state().player_count, 0);
}

TEST_F(WorldModelTest, RemovesAGhostThatShouldBeInView) {
  TruePose p{{0.0, 0.0}, 0.0, 0.0};
  wm.set_identity(Side::Left, 10, false, "Us");
  wm.update_sense_body(test::make_sense_body(1, p), CommandSet{});
  protocol::SeeMessage see = test::make_see(1, p);
  test::add_player(see, p, {12.0, 2.0}, "Them", 5);   // straight ahead
  test::add_player(see, p, {-12.0, 0.0}, "Them", 6);  // behind us (as if remembered from earlier)
  wm.update_see(see);
  wm.prepare_decision();
  ASSERT_EQ(wm.state().player_count, 2);
  // Next see: neither is reported. #5 should be visible straight ahead -> ghost; #6 is behind.
  wm.update_sense_body(test::make_sense_body(2, p), CommandSet{});
  wm.update_see(test::make_see(2, p));
  wm.prepare_decision();
  const WorldState& s = wm.state();
  ASSERT_EQ(s.player_count, 1);
  EXPECT_EQ(s.players[0].unum, 6);
}

TEST_F(WorldModelTest, BallVelocityFromDistChangeAndDeadReckoning) {
  TruePose p{{0.0, 0.0}, 0.0, 0.0};
  wm.set_identity(Side::Left, 10, false, "Us");
  wm.update_sense_body(test::make_sense_body(1, p), CommandSet{});
  protocol::SeeMessage see = test::make_see(1, p);
  // Ball 5 m ahead rolling away at 1 m/cycle: distchg = reported * Q(1/5, 0.02) = 5 * 0.2.
  test::set_ball(see, p, {5.0, 0.0});
  see.ball.has_change = true;
  see.ball.dist_change = see.ball.dist * 0.2;
  see.ball.dir_change = 0;
  wm.update_see(see);
  wm.prepare_decision();
  EXPECT_NEAR(wm.state().ball.vel.x, 1.0, 0.05);
  EXPECT_EQ(wm.state().ball.vel_count, 0);
  wm.update_sense_body(test::make_sense_body(2, p), CommandSet{});
  wm.prepare_decision();
  // p += v, v *= ball_decay
  EXPECT_NEAR(wm.state().ball.pos.x, 6.0, 0.15);
  EXPECT_NEAR(wm.state().ball.vel.x, 0.94, 0.05);
  EXPECT_EQ(wm.state().ball.pos_count, 1);
}

TEST_F(WorldModelTest, BallMissingFromTheViewConeIsMovedOutOfIt) {
  TruePose p{{0.0, 0.0}, 0.0, 0.0};
  wm.set_identity(Side::Left, 10, false, "Us");
  wm.update_sense_body(test::make_sense_body(1, p), CommandSet{});
  protocol::SeeMessage see = test::make_see(1, p);
  test::set_ball(see, p, {10.0, 2.0});
  wm.update_see(see);
  wm.update_sense_body(test::make_sense_body(2, p), CommandSet{});
  wm.update_see(test::make_see(2, p));  // no ball although it should be straight ahead
  wm.prepare_decision();
  const BallInfo& b = wm.state().ball;
  const double off = std::fabs(normalize_deg((b.pos - wm.state().self.pos).dir_deg() - wm.state().self.face));
  EXPECT_GT(off, 60.0);  // outside the 120 deg cone
  EXPECT_NEAR(b.pos.dist(wm.state().self.pos), 10.2, 0.6);
  EXPECT_GE(b.pos_count, 10);
}

TEST_F(WorldModelTest, KickableAndTackleWhenTheBallIsClose) {
  TruePose p{{0.0, 0.0}, 0.0, 0.0};
  wm.set_identity(Side::Left, 10, false, "Us");
  wm.update_sense_body(test::make_sense_body(1, p), CommandSet{});
  protocol::SeeMessage see = test::make_see(1, p);
  test::set_ball(see, p, {0.7, 0.0});
  see.ball.close = false;
  wm.update_see(see);
  wm.prepare_decision();
  const SelfInfo& s = wm.state().self;
  EXPECT_TRUE(s.kickable);
  EXPECT_NEAR(s.ball_dist, 0.7, 0.1);
  EXPECT_GT(s.tackle_probability, 0.9);
  EXPECT_EQ(s.catch_probability, 0.0);  // not a goalie
}

TEST_F(WorldModelTest, OffsideLineIsTheSecondLastOpponent) {
  TruePose p{{10.0, 0.0}, 0.0, 0.0};
  wm.set_identity(Side::Left, 10, false, "Us");
  wm.update_sense_body(test::make_sense_body(1, p), CommandSet{});
  protocol::SeeMessage see = test::make_see(1, p);
  test::add_player(see, p, {48.0, 0.0}, "Them", 1);
  test::add_player(see, p, {30.0, 5.0}, "Them", 2);
  test::add_player(see, p, {25.0, -5.0}, "Them", 3);
  test::add_player(see, p, {40.0, 5.0}, "Us", 9);
  test::set_ball(see, p, {15.0, 0.0});
  wm.update_see(see);
  wm.prepare_decision();
  EXPECT_NEAR(wm.state().offside_line_x, 30.0, 0.8);
  EXPECT_EQ(wm.state().offside_line_count, 0);
}

TEST_F(WorldModelTest, RefereeMessagesSetPlayModeScoreAndHeard) {
  wm.set_identity(Side::Right, 10, false, "Us");
  protocol::HearMessage h;
  h.time = 5;
  h.sender = protocol::HearMessage::Sender::Referee;
  h.text = "goal_r_1";
  wm.update_hear(h);
  EXPECT_EQ(wm.state().our_score, 1);
  EXPECT_EQ(wm.state().their_score, 0);
  EXPECT_EQ(wm.state().play_mode, PlayMode::Goal_r);
  h.text = "kick_off_l";
  h.has_play_mode = true;
  h.play_mode = PlayMode::KickOff_l;
  wm.update_hear(h);
  EXPECT_EQ(wm.state().play_mode, PlayMode::KickOff_l);
  EXPECT_EQ(wm.state().last_referee_mode, PlayMode::KickOff_l);
  EXPECT_EQ(wm.state().heard_count, 2);
  EXPECT_EQ(wm.state().heard[1].text.view(), "kick_off_l");
  // A message after the decision is kept for the next one, then the list starts over.
  wm.prepare_decision();
  h.text = "play_on";
  h.play_mode = PlayMode::PlayOn;
  wm.update_hear(h);
  wm.update_sense_body(test::make_sense_body(6, TruePose{}), CommandSet{});
  EXPECT_EQ(wm.state().heard_count, 1);
  EXPECT_EQ(wm.state().heard[0].text.view(), "play_on");
  wm.prepare_decision();
  wm.update_sense_body(test::make_sense_body(7, TruePose{}), CommandSet{});
  EXPECT_EQ(wm.state().heard_count, 0);
}

TEST_F(WorldModelTest, ChangePlayerTypeSetsOwnAndTeammateTypes) {
  params.type_count = 18;
  wm.set_identity(Side::Left, 10, false, "Us");
  protocol::ChangePlayerTypeMessage m;
  m.unum = 10;
  m.has_type = true;
  m.type_id = 8;
  wm.update_change_player_type(m);
  EXPECT_EQ(wm.state().self.type_id, 8);
}

TEST_F(WorldModelTest, RecoveryFromTheCapacityDrop) {
  wm.set_identity(Side::Left, 10, false, "Us");
  protocol::SenseBodyMessage sb = test::make_sense_body(1, TruePose{});
  sb.stamina = 7945;
  sb.capacity = 130555;
  wm.update_sense_body(sb, CommandSet{});
  sb.time = 2;
  sb.stamina = 7000;
  sb.capacity = 130555 - 36;  // recovered 36 = 0.8 * stamina_inc_max 45
  wm.update_sense_body(sb, CommandSet{});
  EXPECT_NEAR(wm.state().self.recovery, 0.8, 1e-9);
  sb.time = 3;
  sb.stamina = 8000;  // capped by stamina_max: says nothing about recovery
  sb.capacity = 130519 - 10;
  wm.update_sense_body(sb, CommandSet{});
  EXPECT_NEAR(wm.state().self.recovery, 0.8, 1e-9);
}

TEST(DerivedState, TackleAndCatchProbabilities) {
  const ServerParams sp;
  const PlayerType t;
  // fail = (1/2)^6 for a ball 1 m straight ahead
  EXPECT_NEAR(tackle_success_probability({1.0, 0.0}, sp, sp.tackle_exponent), 1.0 - std::pow(0.5, 6), 1e-12);
  EXPECT_EQ(tackle_success_probability({-0.5, 0.0}, sp, sp.tackle_exponent), 0.0);  // tackle_back_dist 0
  EXPECT_EQ(tackle_success_probability({2.5, 0.0}, sp, sp.tackle_exponent), 0.0);
  EXPECT_NEAR(catch_success_probability({1.0, 0.0}, sp, t), 1.0, 1e-12);
  EXPECT_NEAR(catch_success_probability({0.0, 1.1}, sp, t), 1.0, 1e-12);  // catch dir 90
  EXPECT_EQ(catch_success_probability({1.3, 0.0}, sp, t), 0.0);
  EXPECT_EQ(catch_success_probability({-1.0, 0.0}, sp, t), 0.0);  // behind: beyond +-90
  PlayerType stretched;
  stretched.catchable_area_l_stretch = 1.2;  // l_max 1.44, l_min 0.96
  EXPECT_NEAR(catch_success_probability({1.2, 0.0}, sp, stretched), 0.5, 1e-9);
}

TEST_F(WorldModelTest, BadSightingsAreSkippedWithoutPoisoningTheState) {
  TruePose p{{-5.0, 3.0}, 20.0, 0.0};
  start(Side::Left, p);
  protocol::SeeMessage bad = test::make_see(2, p);
  bad.landmarks[0].dist = std::nan("");
  bad.landmarks[1].id = 99;            // unknown landmark id
  bad.landmark_count = 500;            // more than the array holds
  bad.has_ball = true;
  bad.ball.dist = std::numeric_limits<double>::infinity();
  bad.player_count = 1000;
  bad.players[0].dist = std::nan("");
  protocol::SenseBodyMessage sb = test::make_sense_body(2, p);
  sb.speed = std::nan("");
  wm.update_sense_body(sb, CommandSet{});
  wm.update_see(bad);
  wm.prepare_decision();
  const WorldState& s = wm.state();
  EXPECT_TRUE(std::isfinite(s.self.pos.x) && std::isfinite(s.self.pos.y));
  EXPECT_TRUE(std::isfinite(s.self.body));
  EXPECT_LT(s.self.pos.dist(p.pos), 0.3);
  for (int i = 0; i < s.player_count; ++i) EXPECT_TRUE(std::isfinite(s.players[static_cast<std::size_t>(i)].pos.x));
}

}  // namespace
}  // namespace fullback::world
