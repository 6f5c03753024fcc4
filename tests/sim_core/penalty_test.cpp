// Penalty shoot-out after a drawn game (docs/physics.md §12.11).
#include <gtest/gtest.h>

#include <cmath>

#include <fullback/sdk/geom/angle.h>

#include "sim_test_util.h"

namespace fullback::sim::test {
namespace {

// The taker team's field player nearest to the ball goes to it (during setup too) and shoots
// when the mode allows it: left players aim inside the post, right players far wide.
void take_penalties(Simulator& sim) {
  const MatchState& s = sim.state();
  const PlayMode m = s.play_mode;
  Side taker;
  bool setup = false;
  if (m == PlayMode::PenaltyReady_l || m == PlayMode::PenaltyTaken_l) taker = Side::Left;
  else if (m == PlayMode::PenaltyReady_r || m == PlayMode::PenaltyTaken_r) taker = Side::Right;
  else if (m == PlayMode::PenaltySetup_l || m == PlayMode::PenaltySetup_r) {
    taker = m == PlayMode::PenaltySetup_l ? Side::Left : Side::Right;
    setup = true;
  } else {
    return;
  }
  int best = -1;
  for (int i = 0; i < kPlayerSlots; ++i) {
    const Player& p = s.players[i];
    if (!p.enabled || p.side != taker || p.goalie) continue;
    if (best < 0 || p.pos.dist(s.ball.pos) < s.players[best].pos.dist(s.ball.pos)) best = i;
  }
  const Player& p = s.players[best];
  const double goal_x = -side_sign(s.referee.penalty.pen_side) * 52.5;
  const Vec2 aim{goal_x, taker == Side::Left ? 5.0 : 25.0};
  const Vec2 to_ball = s.ball.pos - p.pos;
  if (to_ball.length() < 1.0) {
    if (setup) return;  // a kick during setup is a foul
    sim.apply_body(p.side, p.unum, Kick{100.0, normalize_deg((aim - s.ball.pos).dir_deg() - p.body)});
  } else if (std::fabs(normalize_deg(to_ball.dir_deg() - p.body)) > 10.0) {
    sim.apply_body(p.side, p.unum, Turn{normalize_deg(to_ball.dir_deg() - p.body)});
  } else {
    sim.apply_body(p.side, p.unum, Dash{60.0, 0.0});
  }
}

TEST(PenaltyShootOut, DrawnGameIsDecidedOnPenalties) {
  GameParams gp = noise_free_params();
  gp.server.half_time = 1;
  gp.server.nr_extra_halfs = 0;
  gp.server.penalty_shoot_outs = true;
  gp.server.pen_dist_x = 11.0;            // a real penalty spot
  gp.server.pen_max_goalie_dist_x = 5.0;  // keeper on his line
  Simulator sim(gp, SimulatorOptions{17, true});
  for (const Side side : {Side::Left, Side::Right}) {
    for (int unum = 1; unum <= 4; ++unum) sim.add_player(side, unum, unum == 1);
  }
  std::vector<std::string> heard;
  auto collect = [&] {
    for (const auto& m : sim.messages()) heard.emplace_back(m.text.view());
    sim.clear_messages();
  };
  for (int half = 0; half < 2; ++half) {
    sim.kick_off();
    sim.change_mode(PlayMode::PlayOn);
    for (int i = 0; i < 10; ++i) sim.step();
    collect();
  }
  ASSERT_TRUE(sim.state().play_mode >= PlayMode::PenaltySetup_l && sim.state().play_mode <= PlayMode::PenaltyScore_r) << play_mode_name(sim.state().play_mode);
  ASSERT_TRUE(contains(heard, "penalty_onfield_l") || contains(heard, "penalty_onfield_r"));
  int steps = 0;
  while (sim.state().play_mode != PlayMode::TimeOver && steps < 5000) {
    take_penalties(sim);
    sim.step();
    collect();
    ++steps;
  }
  EXPECT_EQ(sim.state().play_mode, PlayMode::TimeOver);
  EXPECT_TRUE(contains(heard, "penalty_winner_l"));
  const auto& pen = sim.state().referee.penalty;
  EXPECT_EQ(pen.scored[0], 3);
  EXPECT_EQ(pen.scored[1], 0);
  EXPECT_EQ(pen.missed[1], 3);
  EXPECT_TRUE(contains(heard, "penalty_score_l"));
  EXPECT_TRUE(contains(heard, "penalty_miss_r"));
  EXPECT_EQ(sim.state().score[0], sim.state().score[1]);  // the match score itself stays level
}

}  // namespace
}  // namespace fullback::sim::test
