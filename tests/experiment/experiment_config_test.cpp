#include <fullback/experiment/experiment_config.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace fullback::experiment {
namespace {

namespace fs = std::filesystem;

ExperimentConfig parse(const std::string& text) {
  return parse_experiment(text, "exp.toml", fs::path(FULLBACK_SOURCE_DIR) / "experiments", "/b");
}

std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

const char* kOpponent = "[opponent]\nteam = \"../config/teams/default.toml\"\n";

TEST(ExperimentConfig, ReadsArmsOpponentAndDefaults) {
  const auto c = parse(std::string("[experiment]\nname = \"t\"\nmatches = 7\n") + kOpponent +
                       "[[arm]]\nname = \"a\"\nteam = \"../config/teams/paper-noisy.toml\"\n"
                       "[[arm]]\nname = \"b\"\ncommand = \"{build}/start.sh -p {port}\"\nteam_name = \"Bee\"\n"
                       "fullstate = true\nserver_args = [\"server::x=1\"]\n[arm.paper]\nwin_rate = 7.09\n");
  EXPECT_EQ(c.name, "t");
  EXPECT_EQ(c.matches, 7);
  EXPECT_EQ(c.half_time_seconds, 300);
  EXPECT_TRUE(c.alternate_sides);
  EXPECT_EQ(c.out_dir, "experiment-out/t");
  EXPECT_EQ(c.opponent.team_name, "FullbackDefault") << "from the team file's [team] name";
  ASSERT_EQ(c.arms.size(), 2u);
  EXPECT_EQ(c.arms[0].team_name, "PaperWM");
  EXPECT_NE(c.arms[0].command.find("/b/bin/fullback-team' --team '"), std::string::npos) << c.arms[0].command;
  EXPECT_NE(c.arms[0].command.find("paper-noisy.toml"), std::string::npos);
  EXPECT_EQ(c.arms[1].command, "/b/start.sh -p {port}");
  EXPECT_TRUE(c.arms[1].fullstate);
  EXPECT_EQ(c.arms[1].server_args, std::vector<std::string>{"server::x=1"});
  EXPECT_DOUBLE_EQ(*c.arms[1].paper.win_rate, 7.09);
  EXPECT_FALSE(c.arms[1].paper.goals_for);
  EXPECT_EQ(c.baseline, "a") << "the first arm";
}

TEST(ExperimentConfig, ErrorsNameTheFileLineAndField) {
  EXPECT_EQ(error_of(std::string("[experiment]\nmatchs = 3\n") + kOpponent + "[[arm]]\nname = \"a\"\ncommand = \"x\"\nteam_name = \"A\"\n"),
            "exp.toml:2: [experiment]: unknown key 'matchs'");
  EXPECT_EQ(error_of(std::string("[experiment]\nmatches = 0\n") + kOpponent),
            "exp.toml:2: [experiment]: 'matches' = 0.000000 is outside 1.000000..100000.000000");
  EXPECT_NE(error_of(std::string("[experiment]\n") + kOpponent).find("needs at least one [[arm]]"), std::string::npos);
  EXPECT_NE(error_of("[experiment]\n[[arm]]\nname = \"a\"\ncommand = \"x\"\nteam_name = \"A\"\n").find("missing the [opponent]"),
            std::string::npos);
  EXPECT_EQ(error_of(std::string("[experiment]\n") + kOpponent + "[[arm]]\nname = \"a\"\nteam = \"nowhere.toml\"\n")
                .substr(0, 26),
            "exp.toml:6: [[arm]] 1: tea");
  EXPECT_NE(error_of(std::string("[experiment]\n") + kOpponent + "[[arm]]\nname = \"a\"\ncommand = \"x\"\n")
                .find("needs its 'team_name'"),
            std::string::npos);
  EXPECT_NE(error_of(std::string("[experiment]\n") + kOpponent + "[[arm]]\nname = \"a\"\ncommand = \"x\"\nteam = \"y\"\n")
                .find("exactly one of 'team'"),
            std::string::npos);
  EXPECT_NE(error_of(std::string("[experiment]\n") + kOpponent +
                     "[[arm]]\nname = \"a\"\ncommand = \"x\"\nteam_name = \"FullbackDefault\"\n")
                .find("is the opponent's"),
            std::string::npos);
  EXPECT_NE(error_of(std::string("[experiment]\n") + kOpponent + "[[arm]]\nname = \"a\"\ncommand = \"x\"\nteam_name = \"A\"\n"
                     "[[arm]]\nname = \"a\"\ncommand = \"x\"\nteam_name = \"B\"\n")
                .find("used twice"),
            std::string::npos);
  EXPECT_NE(error_of(std::string("[experiment]\nbaseline = \"zz\"\n") + kOpponent +
                     "[[arm]]\nname = \"a\"\ncommand = \"x\"\nteam_name = \"A\"\n")
                .find("baseline 'zz' names no arm"),
            std::string::npos);
  EXPECT_NE(error_of("[experiment\n").find("exp.toml:1:"), std::string::npos);
  EXPECT_NE(error_of(std::string("[experiment]\n") + kOpponent + "[[arm]]\nname = \"a\"\ncommand = \"x\"\nteam_name = \"has space\"\n")
                .find("is not 1..15 letters"),
            std::string::npos);
}

TEST(ExperimentConfig, ShippedExperimentsLoad) {
  for (const char* f : {"three-modes.toml", "predictor-view.toml"}) {
    const fs::path p = fs::path(FULLBACK_SOURCE_DIR) / "experiments" / f;
    const auto c = load_experiment(p, "/b");
    EXPECT_GE(c.arms.size(), 2u) << f;
    EXPECT_EQ(c.opponent.team_name, "FullbackDefault") << f;
    EXPECT_GE(c.matches, 100) << f << ": the issue asks for >= 100 matches per arm";
  }
  const auto three = load_experiment(fs::path(FULLBACK_SOURCE_DIR) / "experiments/three-modes.toml", "/b");
  ASSERT_EQ(three.arms.size(), 3u);
  EXPECT_FALSE(three.arms[0].fullstate);
  EXPECT_TRUE(three.arms[1].fullstate);
  EXPECT_TRUE(three.arms[2].fullstate);
}

}  // namespace
}  // namespace fullback::experiment
