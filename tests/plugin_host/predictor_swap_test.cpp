// Switching a predictor's model is one edited TOML line: no rebuild, a different prediction.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include <fullback/plugin_host/plugin_decision_maker.h>
#include <fullback/testkit/scenario.h>

#include "temp_dir.h"

namespace {

using namespace fullback;
using namespace fullback::host;

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<double> predict_with(const std::filesystem::path& team_file, int unum, const char* name = "ball") {
  const TeamConfig cfg = load_team_config(team_file);
  PluginRegistry reg({.search_dirs = cfg.plugin_paths, .unload = false, .add_default_dirs = false});
  PluginDecisionMaker dm(reg, cfg.role_of(unum), unum, nullptr);
  const Predictor* p = dm.context().predictor(name);
  EXPECT_NE(p, nullptr);
  if (!p) return {};
  const auto s = testkit::Scenario{}.self(unum, {0, 0}).ball({10, 5}, {1.0, -0.5});
  std::vector<double> out(p->output_size());
  p->predict(s.view(), out);
  return out;
}

// A copy of the shipped starter team, with the plugin path pointing at this build.
std::filesystem::path copy_starter_team(const test::TempDir& dir) {
  const std::filesystem::path src = FULLBACK_SOURCE_DIR "/config";
  std::filesystem::copy(src, dir.path() / "config", std::filesystem::copy_options::recursive);
  const auto team = dir.path() / "config/teams/starter.toml";
  std::string text = read(team);
  const std::string paths_line = "paths = [\"../../build/plugins\"]";
  EXPECT_NE(text.find(paths_line), std::string::npos);
  if (text.find(paths_line) != std::string::npos)
    text.replace(text.find(paths_line), paths_line.size(), "paths = [\"" FULLBACK_PLUGIN_DIR "\"]");
  std::ofstream(team) << text;
  return team;
}

// Replaces the one line `from` of a file by `to`.
void edit_line(const std::filesystem::path& file, const std::string& from, const std::string& to) {
  std::string t = read(file);
  ASSERT_NE(t.find(from), std::string::npos) << from;
  t.replace(t.find(from), from.size(), to);
  std::ofstream(file) << t;
}

TEST(PredictorSwap, EditingTheWeightsLineChangesPredictionsWithoutRebuild) {
  test::TempDir dir;
  const auto team = copy_starter_team(dir);

  const auto a = predict_with(team, 7);  // midfielder: predictor "ball"
  ASSERT_EQ(a.size(), 2u);
  EXPECT_DOUBLE_EQ(a[0], 11.0);  // next cycle
  EXPECT_DOUBLE_EQ(a[1], 4.5);

  // The one-line edit.
  const auto role = dir.path() / "config/roles/midfielder.toml";
  std::string role_text = read(role);
  const std::string line = "weights = \"../models/ball_next_a.txt\"";
  ASSERT_NE(role_text.find(line), std::string::npos);
  role_text.replace(role_text.find(line), line.size(), "weights = \"../models/ball_next_b.txt\"");
  std::ofstream(role) << role_text;

  const auto b = predict_with(team, 7);
  ASSERT_EQ(b.size(), 2u);
  EXPECT_NEAR(b[0], 10.0 + 4.4707, 1e-9);  // five cycles ahead
  EXPECT_NEAR(b[1], 5.0 - 0.5 * 4.4707, 1e-9);
  EXPECT_NE(a, b);
}

TEST(PredictorSwap, TwoDnnWeightFilesGiveDifferentPredictions) {
  test::TempDir dir;
  const auto team = copy_starter_team(dir);
  // A second predictor for the midfielders, a network, beside the linear "ball".
  std::ofstream(dir.path() / "config/roles/midfielder.toml", std::ios::app)
      << "\n[predictors.ball_dnn]\nplugin = \"dnn\"\nweights = \"../models/ball_dnn_a.txt\"\nworld = \"noisy\"\n";

  const auto linear = predict_with(team, 7, "ball");
  const auto a = predict_with(team, 7, "ball_dnn");
  ASSERT_EQ(a.size(), 2u);
  EXPECT_NEAR(a[0], 11.0, 1e-6);  // next cycle
  EXPECT_NEAR(a[1], 4.5, 1e-6);
  EXPECT_EQ(linear.size(), 2u) << "both predictors are loaded";

  edit_line(dir.path() / "config/roles/midfielder.toml", "weights = \"../models/ball_dnn_a.txt\"",
            "weights = \"../models/ball_dnn_b.txt\"");
  const auto b = predict_with(team, 7, "ball_dnn");
  ASSERT_EQ(b.size(), 2u);
  EXPECT_NEAR(b[0], 10.0 + 4.4707, 1e-5);  // five cycles ahead
  EXPECT_NEAR(b[1], 5.0 - 0.5 * 4.4707, 1e-5);
  EXPECT_NE(a, b);
}

TEST(PredictorConfig, WeightsAndWorldInThePredictorsTable) {
  test::TempDir dir;
  const auto role = dir.write("r.toml",
                              "[predictors.receiver]\nplugin = \"dnn\"\nweights = \"w.txt\"\nworld = \"fullstate\"\n"
                              "[predictors.receiver.params]\nmax_batch = 8\n"
                              "[predictors.ball]\nplugin = \"linear\"\n[predictors.ball.params]\nweights = \"b.txt\"\n");
  const RoleConfig r = load_role_file(role, "mid");
  ASSERT_EQ(r.predictors.size(), 2u);
  const PredictorConfig& rec = r.predictors[0].name == "receiver" ? r.predictors[0] : r.predictors[1];
  const PredictorConfig& ball = r.predictors[0].name == "receiver" ? r.predictors[1] : r.predictors[0];
  ASSERT_TRUE(rec.world);
  EXPECT_EQ(*rec.world, WorldSource::Fullstate);
  EXPECT_EQ(rec.world_pos.line, 4);
  EXPECT_EQ(rec.params.get_path("weights"), (dir.path() / "w.txt").string());
  EXPECT_EQ(rec.params.get<int>("max_batch"), 8);
  EXPECT_FALSE(ball.world) << "no world =: the model's own";
  EXPECT_TRUE(ball.params.has("weights"));
}

TEST(PredictorConfig, BadWorldAndTwiceGivenParameterAreErrors) {
  test::TempDir dir;
  const auto error = [&](const std::string& text) {
    try {
      load_role_file(dir.write("r.toml", text), "mid");
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error("[predictors.p]\nplugin = \"dnn\"\nworld = \"sideways\"\n")
                .find("r.toml:3:9: world in [predictors.p] of role 'mid' must be \"noisy\" or \"fullstate\", got \"sideways\""),
            std::string::npos)
      << error("[predictors.p]\nplugin = \"dnn\"\nworld = \"sideways\"\n");
  const std::string twice = "[predictors.p]\nplugin = \"dnn\"\nweights = \"a.txt\"\n[predictors.p.params]\nweights = \"b.txt\"\n";
  EXPECT_NE(error(twice).find("r.toml:5:1: parameter 'weights' is given twice"), std::string::npos) << error(twice);
}

}  // namespace
