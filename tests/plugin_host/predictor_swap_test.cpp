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

std::vector<double> predict_with(const std::filesystem::path& team_file, int unum) {
  const TeamConfig cfg = load_team_config(team_file);
  PluginRegistry reg({.search_dirs = cfg.plugin_paths, .unload = false, .add_default_dirs = false});
  PluginDecisionMaker dm(reg, cfg.role_of(unum), unum, nullptr);
  const Predictor* p = dm.context().predictor("ball");
  EXPECT_NE(p, nullptr);
  if (!p) return {};
  const auto s = testkit::Scenario{}.self(unum, {0, 0}).ball({10, 5}, {1.0, -0.5});
  std::vector<double> out(p->output_size());
  p->predict(s.view(), out);
  return out;
}

TEST(PredictorSwap, EditingTheWeightsLineChangesPredictionsWithoutRebuild) {
  // A copy of the shipped starter team, with the plugin path pointing at this build.
  test::TempDir dir;
  const std::filesystem::path src = FULLBACK_SOURCE_DIR "/config";
  std::filesystem::copy(src, dir.path() / "config", std::filesystem::copy_options::recursive);
  const auto team = dir.path() / "config/teams/starter.toml";
  std::string text = read(team);
  const std::string paths_line = "paths = [\"../../build/plugins\"]";
  ASSERT_NE(text.find(paths_line), std::string::npos);
  text.replace(text.find(paths_line), paths_line.size(), "paths = [\"" FULLBACK_PLUGIN_DIR "\"]");
  std::ofstream(team) << text;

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

}  // namespace
