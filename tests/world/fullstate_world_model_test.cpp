#include <gtest/gtest.h>

#include <fullback/sdk/geom/angle.h>
#include <fullback/world/fullstate_world_model.h>

namespace fullback::world {
namespace {

protocol::FullstateMessage make_fullstate() {
  protocol::FullstateMessage fs;
  fs.time = 42;
  fs.play_mode = PlayMode::PlayOn;
  fs.our_score = 2;
  fs.their_score = 1;
  fs.ball_x = 10;
  fs.ball_y = -5;
  fs.ball_vx = 1;
  fs.ball_vy = 0.5;
  auto& a = fs.players[0];
  a.side = Side::Left;
  a.unum = 3;
  a.x = -20;
  a.y = 4;
  a.body = 30;
  a.neck = 10;
  a.type_id = 2;
  auto& b = fs.players[1];
  b.side = Side::Right;
  b.unum = 9;
  b.x = 11;
  b.y = -5;
  b.vx = -0.2;
  b.body = -170;
  b.tackling = true;
  b.card = Card::Yellow;
  fs.player_count = 2;
  return fs;
}

TEST(FullstateWorldModel, LeftSideIsCopiedAsIs) {
  GameParams params;
  FullstateWorldModel fwm(params);
  fwm.set_identity(Side::Left, 3, false, "Us");
  EXPECT_FALSE(fwm.has_data());
  fwm.update_fullstate(make_fullstate());
  fwm.prepare_decision();
  const WorldState& s = fwm.state();
  EXPECT_TRUE(fwm.has_data());
  EXPECT_EQ(s.source, WorldSource::Fullstate);
  EXPECT_EQ(s.time, 42);
  EXPECT_EQ(s.self.pos, Vec2(-20, 4));
  EXPECT_NEAR(s.self.face, 40, 1e-12);
  EXPECT_EQ(s.self.type_id, 2);
  ASSERT_EQ(s.player_count, 1);
  EXPECT_EQ(s.players[0].side, Side::Right);
  EXPECT_TRUE(s.players[0].tackling);
  EXPECT_EQ(s.players[0].card, Card::Yellow);
  EXPECT_EQ(s.our_score, 2);
  EXPECT_NEAR(s.players[0].dist_from_ball, 1.0, 1e-9);
}

TEST(FullstateWorldModel, RightSideIsMirroredAndScoreStaysOwnFirst) {
  GameParams params;
  FullstateWorldModel fwm(params);
  fwm.set_identity(Side::Right, 9, false, "Us");
  fwm.update_fullstate(make_fullstate());
  fwm.prepare_decision();
  const WorldState& s = fwm.state();
  EXPECT_EQ(s.self.pos, Vec2(-11, 5));
  EXPECT_EQ(s.self.vel, Vec2(0.2, -0.0));
  EXPECT_NEAR(angle_diff_deg(s.self.body, 10.0), 0.0, 1e-9);
  EXPECT_EQ(s.ball.pos, Vec2(-10, 5));
  EXPECT_EQ(s.ball.vel, Vec2(-1, -0.5));
  ASSERT_EQ(s.player_count, 1);
  EXPECT_EQ(s.players[0].pos, Vec2(20, -4));
  EXPECT_NEAR(angle_diff_deg(s.players[0].body, 210.0), 0.0, 1e-9);
  EXPECT_EQ(s.our_score, 2);  // fullstate's score is already own-first
  EXPECT_EQ(s.their_score, 1);
}

}  // namespace
}  // namespace fullback::world
