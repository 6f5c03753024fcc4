// The team files shipped in config/ load, and every player's role builds from the real plugins.
#include <gtest/gtest.h>

#include <fullback/plugin_host/plugin_decision_maker.h>
#include <fullback/testkit/scenario.h>

namespace {

using namespace fullback;
using namespace fullback::host;

class ShippedTeam : public ::testing::TestWithParam<const char*> {};

TEST_P(ShippedTeam, LoadsAndEveryPlayerDecides) {
  const TeamConfig cfg = load_team_config(std::string(FULLBACK_SOURCE_DIR "/config/teams/") + GetParam() + ".toml");
  EXPECT_EQ(cfg.start_order().front(), 1) << "goalie first";
  PluginRegistry reg({.search_dirs = {FULLBACK_PLUGIN_DIR}, .unload = false, .add_default_dirs = false});
  for (int unum = 1; unum <= 11; ++unum) {
    PluginDecisionMaker dm(reg, cfg.role_of(unum), unum, nullptr);
    const auto s = testkit::Scenario{}.self(unum, {-10, 0}).ball({0, 0});
    const auto fwm = testkit::Scenario{}.self(unum, {-10, 0}).ball({0, 0}).source(WorldSource::Fullstate);
    CommandSet out;
    dm.decide({s.state(), &fwm.state(), 1000.0}, out);
    EXPECT_TRUE(out.has_body()) << "player " << unum;
    for (Slot slot : {Slot::Move, Slot::Kick, Slot::View}) EXPECT_EQ(dm.stats(slot).exceptions, 0u);
  }
}

TEST(ShippedTeam, PaperModesDifferOnlyInWorlds) {
  const auto dir = std::string(FULLBACK_SOURCE_DIR "/config/teams/");
  const auto noisy = load_team_config(dir + "paper-noisy.toml");
  const auto kick = load_team_config(dir + "paper-kick-fullstate.toml");
  const auto full = load_team_config(dir + "paper-fullstate.toml");
  for (int unum : {1, 5, 9}) {
    EXPECT_EQ(noisy.role_of(unum).kick->world, WorldSource::Noisy);
    EXPECT_EQ(noisy.role_of(unum).move->world, WorldSource::Noisy);
    EXPECT_EQ(kick.role_of(unum).kick->world, WorldSource::Fullstate);
    EXPECT_EQ(kick.role_of(unum).move->world, WorldSource::Noisy);
    EXPECT_EQ(kick.role_of(unum).view->world, WorldSource::Noisy);
    EXPECT_EQ(full.role_of(unum).move->world, WorldSource::Fullstate);
    EXPECT_EQ(full.role_of(unum).view->world, WorldSource::Fullstate);
  }
}

// The paper's modes are the real default team (formation, chain, tactical view), not the starter.
TEST(ShippedTeam, PaperModesAreTheDefaultTeam) {
  const auto dir = std::string(FULLBACK_SOURCE_DIR "/config/teams/");
  const auto def = load_team_config(dir + "default.toml");
  for (const char* mode : {"paper-noisy.toml", "paper-kick-fullstate.toml", "paper-fullstate.toml"}) {
    const auto paper = load_team_config(dir + mode);
    EXPECT_NE(paper.team_name, def.team_name) << mode << ": plays against the default team";
    for (int unum = 1; unum <= 11; ++unum) {
      EXPECT_EQ(paper.role_of(unum).move->plugin, def.role_of(unum).move->plugin) << mode << " " << unum;
      EXPECT_EQ(paper.role_of(unum).kick->plugin, def.role_of(unum).kick->plugin) << mode << " " << unum;
      EXPECT_EQ(paper.role_of(unum).view->plugin, def.role_of(unum).view->plugin) << mode << " " << unum;
    }
    EXPECT_EQ(paper.role_of(9).move->plugin, "formation");
    EXPECT_EQ(paper.role_of(9).kick->plugin, "chain");
    EXPECT_EQ(paper.role_of(9).view->plugin, "tactical");
  }
}

// The guided-view arm of experiments/predictor-view.toml: the default team whose field players'
// tactical view is guided by a dnn receiver predictor (its weights ship separately).
TEST(ShippedTeam, GuidedViewTeamIsTheDefaultTeamWithAGuidedView) {
  const auto def = load_team_config(std::string(FULLBACK_SOURCE_DIR "/config/teams/default.toml"));
  const auto guided = load_team_config(std::string(FULLBACK_SOURCE_DIR "/experiments/teams/predictor-view.toml"));
  EXPECT_NE(guided.team_name, def.team_name);
  for (int unum = 1; unum <= 11; ++unum) {
    const RoleConfig& g = guided.role_of(unum);
    EXPECT_EQ(g.move->plugin, def.role_of(unum).move->plugin) << unum;
    EXPECT_EQ(g.kick->plugin, def.role_of(unum).kick->plugin) << unum;
    EXPECT_EQ(g.view->plugin, "tactical") << unum;
    EXPECT_EQ(g.view->world, WorldSource::Noisy) << unum;
    if (unum == 1) continue;  // the goalie keeps the default view
    EXPECT_EQ(g.view->params.get<std::string>("guide_predictor", {.fallback = std::string()}), "receiver") << unum;
    ASSERT_EQ(g.predictors.size(), 1u) << unum;
    EXPECT_EQ(g.predictors[0].name, "receiver");
    EXPECT_EQ(g.predictors[0].plugin, "dnn");
  }
}

INSTANTIATE_TEST_SUITE_P(Config, ShippedTeam,
                         ::testing::Values("starter", "default", "paper-noisy", "paper-kick-fullstate",
                                           "paper-fullstate"));

}  // namespace
