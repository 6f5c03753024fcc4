// Heterogeneous types: with player::random_seed=42 the generator reproduces the 18 player_type
// messages rcssserver 19 sent (tests/data/sim_core/player_types_seed42.txt, from a real run).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include <fullback/param_wire/param_table.h>
#include <fullback/sim/simulator.h>

#include "sexp.h"

namespace fullback::sim::test {
namespace {

using param_wire::set_param;

std::vector<PlayerType> read_types(const std::string& path) {
  std::ifstream in(path);
  std::vector<PlayerType> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const auto items = parse_sexps(line);
    PlayerType t;
    for (std::size_t i = 1; i < items.at(0).items.size(); ++i) {
      const Sexp& kv = items[0].items[i];
      set_param(t, kv.items.at(0).atom, kv.items.at(1).atom);
    }
    out.push_back(t);
  }
  return out;
}

TEST(PlayerTypes, Seed42ReproducesTheServersTypes) {
  const auto expected = read_types(std::string(FULLBACK_SIM_TEST_DATA) + "/sim_core/player_types_seed42.txt");
  ASSERT_EQ(expected.size(), 18u);
  GameParams gp;
  gp.player.random_seed = 42;
  generate_player_types(gp, 0);
  ASSERT_EQ(gp.type_count, 18);
  auto near6 = [](double a, double b) { return std::fabs(a - b) <= 1e-5 * std::max(1.0, std::fabs(b)); };
  for (int id = 0; id < 18; ++id) {
    const PlayerType& e = expected[id];
    const PlayerType& g = gp.types[id];
    EXPECT_EQ(g.id, e.id);
    EXPECT_TRUE(near6(g.player_speed_max, e.player_speed_max)) << id;
    EXPECT_TRUE(near6(g.stamina_inc_max, e.stamina_inc_max)) << id << ": " << g.stamina_inc_max << " vs " << e.stamina_inc_max;
    EXPECT_TRUE(near6(g.player_decay, e.player_decay)) << id << ": " << g.player_decay << " vs " << e.player_decay;
    EXPECT_TRUE(near6(g.inertia_moment, e.inertia_moment)) << id;
    EXPECT_TRUE(near6(g.dash_power_rate, e.dash_power_rate)) << id;
    EXPECT_TRUE(near6(g.player_size, e.player_size)) << id;
    EXPECT_TRUE(near6(g.kickable_margin, e.kickable_margin)) << id;
    EXPECT_TRUE(near6(g.kick_rand, e.kick_rand)) << id;
    EXPECT_TRUE(near6(g.extra_stamina, e.extra_stamina)) << id;
    EXPECT_TRUE(near6(g.effort_max, e.effort_max)) << id;
    EXPECT_TRUE(near6(g.effort_min, e.effort_min)) << id;
    EXPECT_TRUE(near6(g.catchable_area_l_stretch, e.catchable_area_l_stretch)) << id;
  }
}

}  // namespace
}  // namespace fullback::sim::test
