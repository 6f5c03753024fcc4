// Short synch-mode matches on fullback-sim with the real fullback-team / fullback-player
// programs and plugins. A match passes when the sim's result, its game log and every player's
// exit summary show a clean match: full time, 22 players (and each team's online coach), no
// disconnects, no cycle missed after the kick-off, no parse failures, no server errors, no
// plugin exceptions, and a ball that was kicked and moved.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <cstdio>
#include <set>
#include <string_view>
#include <vector>

#include <fullback/team_config/team_config.h>

#include "match_harness.h"

namespace fullback::integration {
namespace {

namespace fs = std::filesystem;

Programs programs() { return {FULLBACK_SIM, FULLBACK_TEAM, FULLBACK_PLAYER, FULLBACK_PLUGIN_DIR}; }

fs::path team_file(const std::string& profile) { return fs::path(FULLBACK_TEAMS_DIR) / (profile + ".toml"); }

/// A work folder per test, named after it, under the build tree.
fs::path work_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = std::string(info->test_suite_name()) + "." + info->name();
  std::replace(name.begin(), name.end(), '/', '_');
  return fs::path(FULLBACK_INTEGRATION_RUNS_DIR) / name;
}

/// True when some role of the team file decides on the fullstate world (the server must send it).
bool wants_fullstate(const fs::path& file) {
  const host::TeamConfig cfg = host::load_team_config(file);
  for (const auto& [name, role] : cfg.roles)
    for (const auto* slot : {&role.move, &role.kick, &role.view})
      if (*slot && (*slot)->world == WorldSource::Fullstate) return true;
  return false;
}

/// True when fullback-team starts the online coach for this team file.
bool runs_coach(const fs::path& file) {
  return !file.empty() && host::load_team_config(file).coach.enabled;
}

/// Lines of the sim's console that end with `tail` and contain `what`.
int count_lines(const std::string& console, std::string_view what, std::string_view tail) {
  int n = 0;
  std::string_view text = console;
  while (!text.empty()) {
    const std::size_t nl = text.find('\n');
    const std::string_view line = text.substr(0, nl);
    if (line.find(what) != std::string_view::npos && line.ends_with(tail)) ++n;
    text = nl == std::string_view::npos ? std::string_view{} : text.substr(nl + 1);
  }
  return n;
}

/// The times of the sim's "Someone missed a cycle at T" lines.
std::vector<int> missed_cycle_times(const std::string& console) {
  std::vector<int> times;
  constexpr std::string_view kMiss = "Someone missed a cycle at ";
  for (std::size_t at = console.find(kMiss); at != std::string::npos; at = console.find(kMiss, at + 1))
    times.push_back(std::atoi(console.c_str() + at + kMiss.size()));
  return times;
}

bool is_overrun_report(const std::string& line) { return line.find(" share; using the fallback") != std::string::npos; }

/// One team's side of the checks: eleven summaries (numbers 1..11), all clean, and the coach's.
void expect_clean_team(const MatchRun& run, const ConsoleReport& c, const TeamSpec& spec, int cycles) {
  const std::string& team = spec.name;
  const bool plugins = !spec.team_file.empty();
  SCOPED_TRACE("team " + team);
  // The server waits for every player in synch mode, so a player can only have missed what the
  // sim counted; and those must all be before the kick-off (checked on the sim's side).
  const int before_kick_off = static_cast<int>(missed_cycle_times(run.sim_console).size());
  std::set<std::string> numbers;
  for (const PlayerSummary& s : c.summaries) {
    SCOPED_TRACE("player " + s.who);
    EXPECT_EQ(s.team, team);
    numbers.insert(s.who);
    EXPECT_GE(s.cycles, cycles) << "a decision every cycle played";
    EXPECT_LE(s.missed, before_kick_off) << "missed cycles, more than the sim's before the kick-off";
    EXPECT_EQ(s.errors, 0) << "(error ...) replies from the server";
    EXPECT_EQ(s.parse_failures, 0);
  }
  EXPECT_EQ(c.summaries.size(), 11u) << "one exit summary per player";
  EXPECT_EQ(numbers.size(), 11u);
  EXPECT_EQ(numbers.count("?"), 0u) << "a player that never connected";
  long move_calls = 0, overruns = 0;
  for (const SlotStats& s : c.slots) {
    SCOPED_TRACE("player " + std::to_string(s.unum) + " " + s.slot + " slot");
    EXPECT_EQ(s.exceptions, 0);
    EXPECT_EQ(s.fwm_missing, 0) << "the slot asks for fullstate the server does not send";
    if (s.slot == "move") move_calls += s.calls;
    overruns += s.overruns;
  }
  if (plugins) {
    EXPECT_EQ(c.slots.size(), 33u) << "move, kick and view statistics of every player";
    EXPECT_GT(move_calls, 0);
  }
  // Overruns are wall-clock time on a shared machine (and 3x slower under ASan): told, not failed.
  if (overruns > 0) std::printf("note: team %s: %ld plugin overruns (fallback decided)\n", team.c_str(), overruns);
  for (const std::string& p : c.problems)
    if (!is_overrun_report(p)) ADD_FAILURE() << p;
  EXPECT_EQ(count_lines(run.sim_console, "player (" + team + " ", ") connected."), 11);
  if (runs_coach(spec.team_file)) {
    EXPECT_EQ(count_lines(run.sim_console, "online coach (" + team + ")", " connected."), 1);
    ASSERT_EQ(c.coaches.size(), 1u) << "the online coach's exit summary";
    EXPECT_EQ(c.coaches[0].team, team);
    EXPECT_GE(c.coaches[0].last_cycle, cycles) << "the coach stayed to the end";
  } else {
    EXPECT_TRUE(c.coaches.empty());
  }
}

void expect_clean_match(const MatchRun& run, const MatchSpec& spec) {
  ASSERT_TRUE(run.failure.empty()) << run.failure << "\n(logs in " << run.dir << ")";
  SCOPED_TRACE("logs in " + run.dir.string());
  const int cycles = 2 * spec.half_seconds * 10;
  EXPECT_EQ(run.sim_exit, 0);
  EXPECT_EQ(run.result.end_reason, "game_over");
  EXPECT_EQ(run.result.cycles, cycles);
  EXPECT_EQ(run.result.team_l, spec.left.name);
  EXPECT_EQ(run.result.team_r, spec.right.name);
  EXPECT_EQ(run.result.disconnects_during_game, 0);
  // "Someone missed a cycle at T": at time 0, before the kick-off, a player or coach that has
  // just connected may still be starting (its role's plugins build at its first decision) on a
  // busy machine or under ASan; no play is lost then. From the kick-off on, every cycle counts.
  const std::vector<int> missed_at = missed_cycle_times(run.sim_console);
  EXPECT_EQ(static_cast<int>(missed_at.size()), run.result.missed_cycles);
  for (int t : missed_at) EXPECT_EQ(t, 0) << "a cycle missed during the match";
  if (!missed_at.empty()) std::printf("note: %zu cycle(s) missed before the kick-off\n", missed_at.size());

  EXPECT_TRUE(run.game_log.time_over);
  EXPECT_EQ(run.game_log.shows, run.result.steps) << "one show per simulation step";
  EXPECT_EQ(run.game_log.last_time, cycles);
  EXPECT_EQ(run.game_log.left_players, 11);
  EXPECT_EQ(run.game_log.right_players, 11);
  EXPECT_GT(run.game_log.kicks, 0) << "nobody kicked";
  EXPECT_GT(run.game_log.ball_max_dist, 1.0) << "the ball stayed on the centre mark";

  EXPECT_EQ(run.left_exit, 0) << spec.left.name;
  EXPECT_EQ(run.right_exit, 0) << spec.right.name;
  expect_clean_team(run, run.left, spec.left, cycles);
  expect_clean_team(run, run.right, spec.right, cycles);
  std::printf("match %s %d - %d %s: %d cycles, %d steps, %d kicks, ball path %.0f m, %.1f s\n", spec.left.name.c_str(),
              run.result.score_l, run.result.score_r, spec.right.name.c_str(), run.result.cycles, run.result.steps,
              run.game_log.kicks, run.game_log.ball_path, run.wall_seconds);
}

TEST(ShortMatch, DefaultAgainstStarter) {
  MatchSpec spec{{"Default", team_file("default")}, {"Starter", team_file("starter")}, 10, {}, work_dir()};
  const MatchRun run = play_match(programs(), spec);
  expect_clean_match(run, spec);
}

// Eleven fullback-players started without --team-config play the default team file.
TEST(ShortMatch, NoTeamFileAgainstStarter) {
  MatchSpec spec{{"Bare", {}}, {"Starter", team_file("starter")}, 10, {}, work_dir()};
  const MatchRun run = play_match(programs(), spec);
  expect_clean_match(run, spec);
}

/// Every team file shipped in config/teams plays two halves of 50 cycles against players started
/// without a team file, with fullstate sent to it when one of its roles asks for it.
class TeamProfile : public ::testing::TestWithParam<std::string> {};

TEST_P(TeamProfile, PlaysTwoShortHalvesCleanly) {
  const fs::path file = team_file(GetParam());
  ASSERT_TRUE(fs::exists(file)) << file;
  MatchSpec spec{{"Profile", file}, {"Bare", {}}, 5, {}, work_dir()};
  if (wants_fullstate(file)) spec.server_args.push_back("server::fullstate_l=true");
  const MatchRun run = play_match(programs(), spec);
  expect_clean_match(run, spec);
}

/// The team files of config/teams, listed by CMake ("a,b,c"), which re-runs when one is added.
std::vector<std::string> shipped_profiles() {
  std::vector<std::string> names;
  std::string_view all = FULLBACK_SHIPPED_TEAMS;
  while (!all.empty()) {
    const std::size_t comma = all.find(',');
    names.emplace_back(all.substr(0, comma));
    all = comma == std::string_view::npos ? std::string_view{} : all.substr(comma + 1);
  }
  return names;
}

std::string test_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string n = info.param;
  for (char& c : n)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return n;
}

INSTANTIATE_TEST_SUITE_P(Shipped, TeamProfile, ::testing::ValuesIn(shipped_profiles()), test_name);

}  // namespace
}  // namespace fullback::integration
