// Same seed → same match; different seed → different match; a copied simulator continues
// exactly like the original (docs/physics.md §16: one seeded engine owned by the simulator).
#include <gtest/gtest.h>

#include <cstring>

#include "scripted_match.h"

namespace fullback::sim::test {
namespace {

bool same_players_and_ball(const MatchState& a, const MatchState& b) {
  if (a.time != b.time || a.play_mode != b.play_mode || a.score != b.score) return false;
  if (!(a.ball.pos == b.ball.pos) || !(a.ball.vel == b.ball.vel)) return false;
  for (int i = 0; i < kPlayerSlots; ++i) {
    const Player& p = a.players[i];
    const Player& q = b.players[i];
    if (!(p.pos == q.pos) || !(p.vel == q.vel) || p.body != q.body || p.neck != q.neck || p.stamina != q.stamina ||
        p.type != q.type) {
      return false;
    }
  }
  return true;
}

std::vector<std::string> run(Simulator& sim, int steps) {
  std::vector<std::string> messages;
  for (int i = 0; i < steps; ++i) {
    command_scripted_players(sim);
    sim.step();
    for (const auto& m : sim.messages()) messages.push_back(std::to_string(m.time) + " " + std::string(m.text.view()));
    sim.clear_messages();
  }
  return messages;
}

TEST(Determinism, SameSeedSameMatch) {
  Simulator a = make_scripted_match(7);
  Simulator b = make_scripted_match(7);
  const auto ma = run(a, 600);
  const auto mb = run(b, 600);
  EXPECT_TRUE(same_players_and_ball(a.state(), b.state()));
  EXPECT_EQ(ma, mb);
  EXPECT_GT(a.state().time, 500);
  // Something happened: the ball moved away from the kick-off spot and players ran.
  EXPECT_GT(a.state().ball.pos.length() + static_cast<double>(ma.size()), 1.0);
}

TEST(Determinism, DifferentSeedDifferentMatch) {
  Simulator a = make_scripted_match(7);
  Simulator b = make_scripted_match(8);
  run(a, 200);
  run(b, 200);
  EXPECT_FALSE(same_players_and_ball(a.state(), b.state()));
}

TEST(Determinism, DifferentSeedSameTypesWhenPlayerRandomSeedIsFixed) {
  GameParams gp;
  gp.player.random_seed = 42;
  GameParams a = gp, b = gp;
  generate_player_types(a, 1);
  generate_player_types(b, 2);
  ASSERT_EQ(a.type_count, 18);
  for (int t = 0; t < a.type_count; ++t) {
    EXPECT_EQ(a.types[t].player_decay, b.types[t].player_decay);
    EXPECT_EQ(a.types[t].kickable_margin, b.types[t].kickable_margin);
  }
  // Type 0 is the defaults, the others differ from it and respect the speed constraint.
  EXPECT_EQ(a.types[0].player_decay, 0.4);
  int differing = 0;
  for (int t = 1; t < a.type_count; ++t) {
    if (a.types[t].player_decay != 0.4) ++differing;
    const auto& ty = a.types[t];
    const double top = 100.0 * ty.dash_power_rate * ty.effort_max / (1.0 - ty.player_decay);
    EXPECT_GT(top, gp.server.player_speed_max_min - 1e-9);
    EXPECT_LT(top, ty.player_speed_max + 1e-9);
  }
  EXPECT_GT(differing, 10);
}

TEST(Determinism, CopyContinuesIdentically) {
  Simulator a = make_scripted_match(11);
  run(a, 100);
  Simulator b = a;  // fork
  const auto ma = run(a, 200);
  const auto mb = run(b, 200);
  EXPECT_TRUE(same_players_and_ball(a.state(), b.state()));
  EXPECT_EQ(ma, mb);
}

}  // namespace
}  // namespace fullback::sim::test

namespace fullback::sim::test {
namespace {

TEST(PlayerTypeAssignment, FirstKickOffGivesDistinctTypesGoalieFirst) {
  GameParams gp;
  gp.player.random_seed = 42;
  generate_player_types(gp, 0);
  Simulator sim(gp, SimulatorOptions{1, true});
  sim.add_player(Side::Left, 1, true);
  sim.add_player(Side::Left, 2);
  sim.add_player(Side::Left, 3);
  sim.add_player(Side::Right, 5);
  ASSERT_TRUE(sim.change_player_type(Side::Left, 3, 1));  // explicitly substituted: keeps type 1
  sim.kick_off();
  const MatchState& s = sim.state();
  EXPECT_EQ(s.player(Side::Left, 1).type, 0);
  EXPECT_EQ(s.player(Side::Left, 2).type, 2);
  EXPECT_EQ(s.player(Side::Left, 3).type, 1);
  EXPECT_EQ(s.player(Side::Right, 5).type, 0);
  EXPECT_EQ(s.play_mode, PlayMode::KickOff_l);
}

}  // namespace
}  // namespace fullback::sim::test
