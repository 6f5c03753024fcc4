// Team talk in the world model: a teammate's fresher ball or player report is merged, a staler
// one is ignored; and the default say policy says what the player knows best.
#include <gtest/gtest.h>

#include <fullback/protocol/team_message.h>
#include <fullback/world/team_talk.h>
#include <fullback/world/world_model.h>

#include "see_builder.h"

namespace fullback::world {
namespace {

using test::TruePose;

protocol::HearMessage teammate_says(int time, int unum, const protocol::TeamMessageText& text) {
  protocol::HearMessage h;
  h.time = time;
  h.sender = protocol::HearMessage::Sender::Teammate;
  h.has_dir = true;
  h.dir = 30;
  h.unum = unum;
  h.text = text.view();
  return h;
}

protocol::TeamMessageText ball_text(Vec2 pos, Vec2 vel, int age, Vec2 speaker) {
  protocol::TeamMessage m;
  m.kind = protocol::TeamMessage::Kind::Ball;
  m.ball = {pos, vel, age, speaker};
  return protocol::encode_team_message(m);
}

class TeamTalkTest : public ::testing::Test {
 protected:
  TeamTalkTest() : wm(params) {}
  // Self at the centre facing +x sees the ball at rest 10 m ahead in play_on at cycle 1.
  void start() {
    wm.set_identity(Side::Left, 10, false, "Us");
    protocol::HearMessage ref;
    ref.time = 1;
    ref.sender = protocol::HearMessage::Sender::Referee;
    ref.text = "play_on";
    ref.has_play_mode = true;
    ref.play_mode = PlayMode::PlayOn;
    wm.update_hear(ref);
    wm.update_sense_body(test::make_sense_body(1, facing_ball), CommandSet{});
    protocol::SeeMessage see = test::make_see(1, facing_ball);
    test::set_ball(see, facing_ball, {10.0, 0.0});
    wm.update_see(see);
    wm.prepare_decision();
  }
  // Cycles without the ball in view (looking back).
  void look_away(int from, int to) {
    for (int t = from; t <= to; ++t) {
      wm.update_sense_body(test::make_sense_body(t, facing_back), CommandSet{});
      wm.update_see(test::make_see(t, facing_back));
      wm.prepare_decision();
    }
  }
  GameParams params;
  WorldModel wm;
  TruePose facing_ball{{0.0, 0.0}, 0.0, 0.0};
  TruePose facing_back{{0.0, 0.0}, 180.0, 0.0};
};

TEST_F(TeamTalkTest, StaleBallAndAHeardFreshBallGiveTheHeardBall) {
  start();
  look_away(2, 6);
  ASSERT_EQ(wm.state().ball.pos_count, 5);
  ASSERT_LT(wm.state().ball.pos.dist({10.0, 0.0}), 0.3);
  // At cycle 7 teammate 7 (said at 6, he saw it then): kicked, now at (20, 5) rolling at 1.5 m/cycle.
  wm.update_sense_body(test::make_sense_body(7, facing_back), CommandSet{});
  wm.update_hear(teammate_says(7, 7, ball_text({20.0, 5.0}, {1.5, 0.0}, 0, {18.0, 5.0})));
  wm.update_see(test::make_see(7, facing_back));
  wm.prepare_decision();
  const BallInfo& b = wm.state().ball;
  EXPECT_EQ(wm.heard_balls_used(), 1);
  // One step on from the report: p + v, v * decay.
  EXPECT_NEAR(b.pos.x, 21.5, 0.3);
  EXPECT_NEAR(b.pos.y, 5.0, 0.3);
  EXPECT_NEAR(b.vel.x, 1.5 * params.server.ball_decay, 0.1);
  EXPECT_EQ(b.pos_count, 1);
  EXPECT_LE(b.vel_count, 1);
  // The speaker is known where he said he was.
  bool found = false;
  for (int i = 0; i < wm.state().player_count; ++i) {
    const PlayerInfo& p = wm.state().players[static_cast<std::size_t>(i)];
    if (p.side == Side::Left && p.unum == 7) {
      found = true;
      EXPECT_LT(p.pos.dist({18.0, 5.0}), 0.5);
      EXPECT_EQ(p.pos_count, 1);
    }
  }
  EXPECT_TRUE(found);
}

TEST_F(TeamTalkTest, AHeardBallOlderThanOursIsIgnored) {
  start();
  look_away(2, 2);  // ours: seen one cycle ago
  ASSERT_EQ(wm.state().ball.pos_count, 1);
  wm.update_sense_body(test::make_sense_body(3, facing_back), CommandSet{});
  // The teammate last saw it 2 cycles before he spoke: 3 cycles old here, ours is 2.
  wm.update_hear(teammate_says(3, 7, ball_text({30.0, -10.0}, {0.0, 0.0}, 2, {28.0, -10.0})));
  wm.prepare_decision();
  EXPECT_EQ(wm.heard_balls_used(), 0);
  EXPECT_LT(wm.state().ball.pos.dist({10.0, 0.0}), 0.3);
  EXPECT_EQ(wm.state().ball.pos_count, 2);
}

TEST_F(TeamTalkTest, AConsistentHeardBallIsFusedNotReplaced) {
  start();
  look_away(2, 4);
  const Vec2 before = wm.state().ball.pos;
  wm.update_sense_body(test::make_sense_body(5, facing_back), CommandSet{});
  wm.update_hear(teammate_says(5, 9, ball_text({10.1, 0.1}, {0.0, 0.0}, 0, {12.0, 0.0})));
  wm.prepare_decision();
  EXPECT_EQ(wm.heard_balls_used(), 1);
  EXPECT_LT(wm.state().ball.pos.dist({10.0, 0.0}), 0.2);
  EXPECT_LT(wm.state().ball.pos.dist(before), 0.2);
  EXPECT_EQ(wm.state().ball.pos_count, 1);
}

TEST_F(TeamTalkTest, ForeignAndOwnMessagesChangeNothing) {
  start();
  look_away(2, 4);
  wm.update_sense_body(test::make_sense_body(5, facing_back), CommandSet{});
  protocol::HearMessage helios = teammate_says(5, 7, protocol::TeamMessageText{});
  helios.text = "RZXM TO5WT";  // a helios-base teammate (real traffic)
  wm.update_hear(helios);
  wm.update_hear(teammate_says(5, 10, ball_text({30, 0}, {}, 0, {29, 0})));  // our own number
  const protocol::TeamMessageText opp_text = ball_text({30, 0}, {}, 0, {29, 0});  // outlives the view in opp
  protocol::HearMessage opp = teammate_says(5, 0, opp_text);
  opp.sender = protocol::HearMessage::Sender::Opponent;
  wm.update_hear(opp);
  wm.prepare_decision();
  EXPECT_EQ(wm.heard_balls_used(), 0);
  EXPECT_LT(wm.state().ball.pos.dist({10.0, 0.0}), 0.3);
  EXPECT_EQ(wm.state().heard_count, 3);  // still listed for the decision
}

TEST_F(TeamTalkTest, HeardPlayersAreAddedAndOursSeenNowWin) {
  start();
  protocol::TeamMessage m;
  m.kind = protocol::TeamMessage::Kind::Players;
  m.players[0] = {false, 5, {30.0, -10.0}, 0};
  m.players[1] = {true, 10, {-40.0, 0.0}, 0};  // the listener himself: skipped
  wm.update_sense_body(test::make_sense_body(2, facing_ball), CommandSet{});
  wm.update_hear(teammate_says(2, 8, protocol::encode_team_message(m)));
  wm.prepare_decision();
  int theirs5 = 0;
  for (int i = 0; i < wm.state().player_count; ++i) {
    const PlayerInfo& p = wm.state().players[static_cast<std::size_t>(i)];
    EXPECT_FALSE(p.side == Side::Left && p.unum == 10);
    if (p.side == Side::Right && p.unum == 5) {
      ++theirs5;
      EXPECT_LT(p.pos.dist({30.0, -10.0}), 0.3);
      EXPECT_EQ(p.pos_count, 1);
    }
  }
  EXPECT_EQ(theirs5, 1);
}

TEST_F(TeamTalkTest, APlayerSeenKickingAtTheUnseenBallAgesItsEstimate) {
  start();
  look_away(2, 2);
  ASSERT_EQ(wm.state().ball.pos_count, 1);
  // At cycle 3 the ball (70 degrees to the right) is just outside the normal view cone, but an
  // opponent next to it, inside the cone, is seen kicking.
  const TruePose facing_side{{0.0, 0.0}, 70.0, 0.0};
  wm.update_sense_body(test::make_sense_body(3, facing_side), CommandSet{});
  protocol::SeeMessage see = test::make_see(3, facing_side);
  protocol::SeenPlayer& kicker = test::add_player(see, facing_side, {9.0, 2.0}, "Them", 4);
  kicker.kicking = true;
  wm.update_see(see);
  wm.prepare_decision();
  EXPECT_GE(wm.state().ball.pos_count, 5);
  EXPECT_GE(wm.state().ball.vel_count, 5);
  // A teammate's report one cycle old is now fresher than ours and taken.
  wm.update_sense_body(test::make_sense_body(4, facing_side), CommandSet{});
  wm.update_hear(teammate_says(4, 7, ball_text({16.0, 2.0}, {1.0, 0.0}, 0, {14.0, 2.0})));
  wm.prepare_decision();
  EXPECT_EQ(wm.heard_balls_used(), 1);
  EXPECT_NEAR(wm.state().ball.pos.x, 17.0, 0.3);
  EXPECT_EQ(wm.state().ball.pos_count, 1);
}

TEST_F(TeamTalkTest, NobodyKickingLeavesTheEstimateAlone) {
  start();
  look_away(2, 2);
  const TruePose facing_side{{0.0, 0.0}, 70.0, 0.0};
  wm.update_sense_body(test::make_sense_body(3, facing_side), CommandSet{});
  protocol::SeeMessage see = test::make_see(3, facing_side);
  test::add_player(see, facing_side, {9.0, 2.0}, "Them", 4);
  wm.update_see(see);
  wm.prepare_decision();
  EXPECT_EQ(wm.state().ball.pos_count, 2);
}

// docs/physics.md §7, measured: a ball 0.5 m ahead and (kick 100 0) travel 2.58911 in the first
// step, then 2.43376.
TEST_F(TeamTalkTest, OwnKickMovesTheBallByTheKickedVelocityFirst) {
  wm.set_identity(Side::Left, 10, false, "Us");
  protocol::SenseBodyMessage sb = test::make_sense_body(1, facing_ball);
  wm.update_sense_body(sb, CommandSet{});
  protocol::SeeMessage see = test::make_see(1, facing_ball);
  test::set_ball(see, facing_ball, {0.5, 0.0});
  wm.update_see(see);
  wm.prepare_decision();
  ASSERT_NEAR(wm.state().ball.pos.x, 0.5, 0.03);
  CommandSet kick;
  kick.body = Kick{100, 0};
  // What this player says while kicking: the ball and the velocity his kick gives it.
  const auto said = protocol::decode_team_message(compose_team_message(wm.state(), kick)->view());
  ASSERT_TRUE(said);
  ASSERT_EQ(said->kind, protocol::TeamMessage::Kind::Ball);
  EXPECT_NEAR(said->ball.vel.x, 2.58911, 0.05);
  sb = test::make_sense_body(2, facing_ball);
  sb.kick_count = 1;
  wm.update_sense_body(sb, kick);
  wm.prepare_decision();
  EXPECT_NEAR(wm.state().ball.pos.x, 0.5 + 2.58911, 0.05);
  EXPECT_NEAR(wm.state().ball.vel.x, 2.43376, 0.05);
}

TEST(TeamTalkPolicy, SaysTheBallItSeesOrThePlayersNearIt) {
  GameParams params;
  WorldState ws;
  ws.params = &params;
  ws.valid = true;
  ws.self.side = Side::Left;
  ws.self.unum = 6;
  ws.self.pos = {-5, 3};
  ws.ball.pos = {2, 1};
  ws.ball.vel = {0.5, -0.2};
  ws.ball.pos_count = 0;
  ws.player_count = 3;
  ws.players[0] = PlayerInfo{};
  ws.players[0].side = Side::Right;
  ws.players[0].unum = 4;
  ws.players[0].pos = {3, 1};
  ws.players[0].pos_count = 0;
  ws.players[0].dist_from_ball = 1;
  ws.players[1] = ws.players[0];
  ws.players[1].side = Side::Left;
  ws.players[1].unum = 9;
  ws.players[1].pos = {6, 1};
  ws.players[1].dist_from_ball = 4;
  ws.players[2] = ws.players[0];
  ws.players[2].unum = 0;  // not identified: never reported
  ws.players[2].dist_from_ball = 0.5;
  ws.players[3] = ws.players[1];
  ws.players[3].unum = 2;
  ws.players[3].pos = {1, 1};
  ws.players[3].dist_from_ball = 1.5;
  ws.player_count = 4;
  ws.time = 0;  // (time + unum) % 3 == 0: this player's cycle for players reports

  CommandSet dash;
  dash.body = Dash{100, 0};
  const auto said = compose_team_message(ws, dash);
  ASSERT_TRUE(said);
  const auto m = protocol::decode_team_message(said->view());
  ASSERT_TRUE(m);
  ASSERT_EQ(m->kind, protocol::TeamMessage::Kind::Ball);
  EXPECT_LT(m->ball.pos.dist(ws.ball.pos), 0.08);
  EXPECT_LT(m->ball.vel.dist(ws.ball.vel), 0.01);
  EXPECT_LT(m->ball.speaker_pos.dist(ws.self.pos), 0.36);

  // Tackling: the ball he sees is about to change unpredictably; he reports the players nearest it.
  CommandSet kick;
  kick.body = Tackle{0, std::nullopt};
  const auto k = protocol::decode_team_message(compose_team_message(ws, kick)->view());
  ASSERT_TRUE(k);
  ASSERT_EQ(k->kind, protocol::TeamMessage::Kind::Players);
  EXPECT_FALSE(k->players[0].ours);
  EXPECT_EQ(k->players[0].unum, 4);
  EXPECT_TRUE(k->players[1].ours);
  EXPECT_EQ(k->players[1].unum, 2);
  // Players reports: only on his cycles, and never from the two of us nearest the ball (the
  // ones others listen to first).
  ws.time = 1;
  EXPECT_FALSE(compose_team_message(ws, kick));
  ws.time = 0;
  ws.players[1].pos = {-20, 3};
  EXPECT_FALSE(compose_team_message(ws, kick));
  ws.players[1].pos = {6, 1};

  // Nothing fresh: nothing said.
  ws.ball.pos_count = 2;
  for (int i = 0; i < 4; ++i) ws.players[static_cast<std::size_t>(i)].pos_count = 1;
  EXPECT_FALSE(compose_team_message(ws, dash));
  ws.valid = false;
  ws.ball.pos_count = 0;
  EXPECT_FALSE(compose_team_message(ws, dash));

  // A teammate has the ball at his feet: tell him who is coming, their players beyond the
  // visible distance (3 m) he senses anyway; the ball only when none is seen.
  ws.valid = true;
  ws.ball.pos_count = 0;
  for (int i = 0; i < 4; ++i) ws.players[static_cast<std::size_t>(i)].pos_count = 0;
  ws.players[3].dist_from_ball = 0.6;  // our 2 holds it
  ws.players[4] = ws.players[0];
  ws.players[4].unum = 7;
  ws.players[4].pos = {10, 1};
  ws.players[4].dist_from_ball = 8;
  ws.player_count = 5;
  const auto threat = protocol::decode_team_message(compose_team_message(ws, dash)->view());
  ASSERT_TRUE(threat);
  ASSERT_EQ(threat->kind, protocol::TeamMessage::Kind::Players);
  EXPECT_FALSE(threat->players[0].ours);
  EXPECT_EQ(threat->players[0].unum, 7) << "their 4 is 1 m from the ball: the holder senses him";
  ws.players[4].pos_count = 1;  // not seen now: nothing to tell of their players
  const auto plain = protocol::decode_team_message(compose_team_message(ws, dash)->view());
  ASSERT_TRUE(plain);
  EXPECT_EQ(plain->kind, protocol::TeamMessage::Kind::Ball);
  ws.players[3].dist_from_ball = 1.5;
  ws.players[4].pos_count = 0;
  ws.player_count = 4;

  // Listen to the teammate nearest the ball.
  ws.valid = true;
  EXPECT_EQ(attention_target(ws), 2);
  ws.players[3].pos_count = 50;  // long unseen: not a reliable choice
  EXPECT_EQ(attention_target(ws), 9);
  ws.players[1].pos_count = 50;
  EXPECT_EQ(attention_target(ws), 0);
}

}  // namespace
}  // namespace fullback::world
