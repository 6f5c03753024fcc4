#include <fullback/agent/player_options.h>

#include <vector>

#include <gtest/gtest.h>

using fullback::agent::LogLevel;
using fullback::agent::ParsedOptions;
using fullback::agent::parse_player_options;

namespace {

ParsedOptions parse(std::vector<std::string_view> args) { return parse_player_options(std::span<const std::string_view>(args)); }

}  // namespace

TEST(PlayerOptions, Defaults) {
  const auto p = parse({});
  ASSERT_EQ(p.outcome, ParsedOptions::Outcome::Run);
  EXPECT_EQ(p.options.host, "127.0.0.1");
  EXPECT_EQ(p.options.port, 6000);
  EXPECT_EQ(p.options.version, 19);
  EXPECT_FALSE(p.options.goalie);
  EXPECT_FALSE(p.options.coach);
  EXPECT_EQ(p.options.log_level, LogLevel::Warn);
  EXPECT_EQ(p.options.server_wait_seconds, 5);
  EXPECT_EQ(p.options.connect_port(), 6000);
  EXPECT_TRUE(p.options.team_talk);
}

TEST(PlayerOptions, AllOptions) {
  const auto p = parse({"--host", "localhost", "--port=7000", "--team", "Red_1", "--goalie", "--version", "18",
                        "--log-level", "debug", "--log-dir", "/tmp/x", "--team-config", "team.toml", "--reconnect", "4",
                        "--server-wait", "2.5", "--wm-accuracy-dir", "/tmp/acc", "--belief-log", "/tmp/bel", "--no-team-talk"});
  ASSERT_EQ(p.outcome, ParsedOptions::Outcome::Run) << p.error;
  EXPECT_FALSE(p.options.team_talk);
  EXPECT_EQ(p.options.host, "localhost");
  EXPECT_EQ(p.options.port, 7000);
  EXPECT_EQ(p.options.team, "Red_1");
  EXPECT_TRUE(p.options.goalie);
  EXPECT_EQ(p.options.version, 18);
  EXPECT_EQ(p.options.log_level, LogLevel::Debug);
  EXPECT_EQ(p.options.log_dir, "/tmp/x");
  EXPECT_EQ(p.options.team_config, "team.toml");
  EXPECT_EQ(p.options.wm_accuracy_dir, "/tmp/acc");
  EXPECT_EQ(p.options.belief_log_dir, "/tmp/bel");
  EXPECT_EQ(p.options.reconnect_unum, 4);
  EXPECT_DOUBLE_EQ(p.options.server_wait_seconds, 2.5);
}

TEST(PlayerOptions, ShortForms) {
  const auto p = parse({"-h", "10.0.0.1", "-p", "6100", "-t", "Blue", "-g"});
  ASSERT_EQ(p.outcome, ParsedOptions::Outcome::Run) << p.error;
  EXPECT_EQ(p.options.host, "10.0.0.1");
  EXPECT_EQ(p.options.port, 6100);
  EXPECT_EQ(p.options.team, "Blue");
  EXPECT_TRUE(p.options.goalie);
}

TEST(PlayerOptions, CoachUsesTheOnlineCoachPort) {
  auto p = parse({"--coach", "--port", "6000"});
  ASSERT_EQ(p.outcome, ParsedOptions::Outcome::Run);
  EXPECT_EQ(p.options.connect_port(), 6000);  // an explicit port is taken as given
  p = parse({"--coach"});
  EXPECT_EQ(p.options.connect_port(), 6002);
}

TEST(PlayerOptions, Help) { EXPECT_EQ(parse({"--team", "A", "--help"}).outcome, ParsedOptions::Outcome::Help); }

TEST(PlayerOptions, ErrorsNameTheOption) {
  struct Case { std::vector<std::string_view> args; const char* needle; };
  const std::vector<Case> cases = {
      {{"--port", "abc"}, "--port"},
      {{"--port", "70000"}, "--port"},
      {{"--port"}, "--port"},
      {{"--team", "ThisNameIsTooLong"}, "--team"},
      {{"--team", "bad name"}, "--team"},
      {{"--version", "17"}, "--version"},
      {{"--version", "x"}, "--version"},
      {{"--reconnect", "12"}, "--reconnect"},
      {{"--log-level", "loud"}, "--log-level"},
      {{"--goalie=yes"}, "--goalie"},
      {{"--frobnicate"}, "--frobnicate"},
      {{"stray"}, "stray"},
      {{"--coach", "--goalie"}, "--coach"},
  };
  for (const auto& c : cases) {
    const auto p = parse(c.args);
    EXPECT_EQ(p.outcome, ParsedOptions::Outcome::Error) << c.needle;
    EXPECT_NE(p.error.find(c.needle), std::string::npos) << p.error;
  }
}

TEST(PlayerOptions, UsageMentionsEveryOption) {
  const std::string u = fullback::agent::player_usage("fullback-player");
  for (const char* o : {"--host", "--port", "--team", "--goalie", "--coach", "--reconnect", "--version", "--log-level",
                        "--log-dir", "--team-config", "--wm-accuracy-dir", "--belief-log", "--help"})
    EXPECT_NE(u.find(o), std::string::npos) << o;
}

TEST(PlayerOptions, DatasetOptions) {
  const auto p = parse({"--team-config", "t.toml", "--dataset-dir", "/data/ds", "--dataset-match", "12", "--dataset-truth"});
  ASSERT_EQ(p.outcome, ParsedOptions::Outcome::Run) << p.error;
  EXPECT_EQ(p.options.dataset_dir, "/data/ds");
  EXPECT_EQ(p.options.dataset_match, 12);
  EXPECT_TRUE(p.options.dataset_truth);
  EXPECT_EQ(parse({}).options.dataset_match, -1) << "not given: the team file's";
  EXPECT_EQ(parse({"--dataset-match", "-3"}).error, "--dataset-match needs a match number 0..16000000");
  EXPECT_EQ(parse({"--dataset-dir"}).error, "--dataset-dir needs a directory");
  EXPECT_EQ(parse({"--dataset-truth=yes"}).error, "--dataset-truth takes no value");
}
