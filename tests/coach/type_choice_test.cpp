// The assignment policy on recorded type sets: rcssserver 19 with player::random_seed=42
// (v19_olcoach.txt) and the time-seeded set of a helios-base match (helios_coach_start.txt).
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>

#include <fullback/coach/coach_settings.h>
#include <fullback/coach/type_choice.h>

#include "coach_test_util.h"

namespace fullback::coach {
namespace {

TypeBudget budget(int type_count, int each, int type0 = -1) {
  TypeBudget b;
  b.type_count = type_count;
  for (int t = 0; t < type_count; ++t) b.left[static_cast<std::size_t>(t)] = each;
  if (type0 >= 0) b.left[0] = type0;
  return b;
}

ChoiceSettings helios_like() {
  ChoiceSettings s;
  for (int u = 1; u <= 11; ++u) s.want[static_cast<std::size_t>(u)] = u == 1 ? TypeWant::Default : TypeWant::Speed;
  s.order = {1, 11, 2, 3, 10, 9, 6, 4, 5, 7, 8};  // helios-base sample_coach: goalie, then "wing player has priority"
  return s;
}

// What helios-base's coach sent for this type set (the transcript's own send lines).
std::map<int, int> recorded_helios_changes() {
  std::map<int, int> sent;
  for (const auto& l : test::read_lines("helios_coach_start.txt")) {
    int u = 0, t = 0;
    if (!l.from_server && std::sscanf(l.text.c_str(), "(change_player_type %d %d)", &u, &t) == 2) sent[u] = t;
  }
  return sent;
}

TEST(TypeChoice, AllSpeedPolicyReproducesHeliosBaseChoices) {
  const auto rec = test::recorded_types("helios_coach_start.txt");
  const auto sent = recorded_helios_changes();
  ASSERT_EQ(sent.size(), 11u);
  const auto plan = plan_types(rec.profiles, budget(18, rec.player.pt_max), helios_like());
  for (const auto& [u, t] : sent) EXPECT_EQ(plan[static_cast<std::size_t>(u)], t) << "player " << u;
}

TEST(TypeChoice, FastestTypeGoesToTheFirstSpeedPlayer) {
  for (const char* file : {"v19_olcoach.txt", "helios_coach_start.txt"}) {
    const auto rec = test::recorded_types(file);
    const CoachSettings s = default_settings("T");
    const auto plan = plan_types(rec.profiles, budget(18, 1), s.choice);
    ASSERT_EQ(s.choice.order.front(), 1);  // the goalie keeps type 0 first
    const int first = s.choice.order[1];
    ASSERT_EQ(s.choice.want[static_cast<std::size_t>(first)], TypeWant::Speed);
    double top = 0;
    for (const auto& p : rec.profiles) top = std::max(top, p.real_speed_max);
    EXPECT_GE(rec.profiles[static_cast<std::size_t>(plan[static_cast<std::size_t>(first)])].real_speed_max, top - 0.01) << file;
  }
}

TEST(TypeChoice, DefaultPolicyGivesDistinctTypesGoalieZeroForwardsFasterThanTheRest) {
  for (const char* file : {"v19_olcoach.txt", "helios_coach_start.txt"}) {
    const auto rec = test::recorded_types(file);
    const CoachSettings s = default_settings("T");
    const auto plan = plan_types(rec.profiles, budget(18, 1), s.choice);
    EXPECT_EQ(plan[1], 0) << file;
    std::set<int> used;
    for (int u = 1; u <= 11; ++u) {
      ASSERT_GE(plan[static_cast<std::size_t>(u)], 0) << file << " player " << u;
      EXPECT_TRUE(used.insert(plan[static_cast<std::size_t>(u)]).second) << file << " type used twice (pt_max 1)";
    }
    // Every forward is faster (within the tolerance) than every type nobody took.
    for (int u = 9; u <= 11; ++u) {
      const double v = rec.profiles[static_cast<std::size_t>(plan[static_cast<std::size_t>(u)])].real_speed_max;
      for (const auto& p : rec.profiles) {
        if (used.count(p.id)) continue;
        EXPECT_GE(v, p.real_speed_max - s.choice.speed_tolerance) << file << " player " << u << " vs " << p.id;
      }
    }
    // Every defender and midfielder scores at least as well on stamina as every type nobody took.
    for (int u = 2; u <= 8; ++u) {
      const auto& mine = rec.profiles[static_cast<std::size_t>(plan[static_cast<std::size_t>(u)])];
      for (const auto& p : rec.profiles) {
        if (used.count(p.id)) continue;
        EXPECT_GE(stamina_score(mine, rec.profiles, s.choice), stamina_score(p, rec.profiles, s.choice)) << file << " player " << u;
      }
    }
  }
}

TEST(TypeChoice, StaminaWantPrefersEconomyWhenOnlyStaminaCounts) {
  const auto rec = test::recorded_types("v19_olcoach.txt");
  ChoiceSettings s;
  s.kick_weight = s.speed_weight = 0;
  const int t = choose_type(TypeWant::Stamina, rec.profiles, budget(18, 1), s);
  for (const auto& p : rec.profiles) EXPECT_LE(rec.profiles[static_cast<std::size_t>(t)].stamina_per_metre, p.stamina_per_metre + 1e-12);
  s.stamina_weight = 0;
  s.kick_weight = 1;
  const int k = choose_type(TypeWant::Stamina, rec.profiles, budget(18, 1), s);
  for (const auto& p : rec.profiles) EXPECT_GE(rec.profiles[static_cast<std::size_t>(k)].kickable_area, p.kickable_area - 1e-12);
}

TEST(TypeChoice, StaminaScoreRisesWithEachOfItsParts) {
  const auto rec = test::recorded_types("v19_olcoach.txt");
  const ChoiceSettings s;
  TypeProfile base = rec.profiles[5];
  const double score = stamina_score(base, rec.profiles, s);
  TypeProfile better = base;
  better.stamina_per_metre -= 1;
  EXPECT_GT(stamina_score(better, rec.profiles, s), score);
  better = base;
  better.kickable_area += 0.01;
  EXPECT_GT(stamina_score(better, rec.profiles, s), score);
  better = base;
  better.real_speed_max += 0.01;
  EXPECT_GT(stamina_score(better, rec.profiles, s), score);
}

TEST(TypeChoice, PtMaxTwoLetsTwoPlayersShareTheFastestType) {
  const auto rec = test::recorded_types("v19_olcoach.txt");
  const CoachSettings s = default_settings("T");
  const auto plan = plan_types(rec.profiles, budget(18, 2), s.choice);
  std::map<int, int> count;
  for (int u = 1; u <= 11; ++u) ++count[plan[static_cast<std::size_t>(u)]];
  for (const auto& [t, n] : count) EXPECT_LE(n, 2) << "type " << t;
  EXPECT_EQ(plan[11], plan[10]);  // the two first choosers both want speed: the same best type
}

TEST(TypeChoice, TypeZeroForEveryDefaultPlayerOnlyWithAllowMultDefaultType) {
  const auto rec = test::recorded_types("v19_olcoach.txt");
  ChoiceSettings s;
  for (int u = 1; u <= 11; ++u) s.want[static_cast<std::size_t>(u)] = TypeWant::Default;
  auto plan = plan_types(rec.profiles, budget(18, 1, 11), s);  // allow_mult_default_type
  for (int u = 1; u <= 11; ++u) EXPECT_EQ(plan[static_cast<std::size_t>(u)], 0);
  plan = plan_types(rec.profiles, budget(18, 1), s);           // pt_max 1 counts type 0 too
  EXPECT_EQ(std::count(plan.begin() + 1, plan.end(), 0), 1);
}

TEST(TypeChoice, NoTypeLeftGivesMinusOne) {
  const auto rec = test::recorded_types("v19_olcoach.txt");
  ChoiceSettings s;
  EXPECT_EQ(choose_type(TypeWant::Speed, rec.profiles, budget(18, 0), s), -1);
  const auto plan = plan_types(std::span(rec.profiles).first(5), budget(5, 1), default_settings("T").choice);
  EXPECT_EQ(std::count(plan.begin() + 1, plan.end(), -1), 6);  // 5 types for 11 players
  // Profiles not indexed by id are refused, not misread.
  std::vector<TypeProfile> shuffled(rec.profiles.rbegin(), rec.profiles.rend());
  EXPECT_EQ(choose_type(TypeWant::Speed, shuffled, budget(18, 1), s), -1);
}

TEST(TypeChoice, FullOrderKeepsTheGivenNumbersFirstAndAddsTheRest) {
  const std::vector<int> first = {9, 9, 0, 12, 2};
  const auto order = full_order(first);
  ASSERT_EQ(order.size(), 11u);
  EXPECT_EQ(order[0], 9);
  EXPECT_EQ(order[1], 2);
  EXPECT_EQ(order[2], 1);
}

}  // namespace
}  // namespace fullback::coach
