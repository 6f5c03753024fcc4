// PluginDecisionMaker: slot choice, world choice, and faults that fall back and keep playing.
#include <gtest/gtest.h>

#include <sstream>

#include <fullback/plugin_host/plugin_decision_maker.h>
#include <fullback/testkit/scenario.h>

#include "temp_dir.h"

namespace {

using namespace fullback;
using namespace fullback::host;
using testkit::Scenario;

PluginRegistry registry() {
  return PluginRegistry({.search_dirs = {FIXTURE_DIR, FULLBACK_PLUGIN_DIR}, .unload = false, .add_default_dirs = false});
}

struct Fixture {
  test::TempDir dir;
  std::filesystem::path role_file;
  RoleConfig role(const std::string& text) {
    role_file = dir.write("role.toml", text);
    return load_role_file(role_file, "tester");
  }
};

TEST(PluginDecisionMaker, KickableRunsKickSlotElseMoveSlotAndViewEveryCycle) {
  Fixture f;
  PluginRegistry reg = registry();
  PluginDecisionMaker dm(reg, f.role("[move]\nplugin = \"slow\"\n[move.params]\nsleep_ms = 0\n"
                                     "[kick]\nplugin = \"strict_params\"\n[kick.params]\npower = 33\n"
                                     "[view]\nplugin = \"starter_view\"\n"),
                         7, nullptr);
  const auto kickable = Scenario{}.self(7, {0, 0}).ball({0.5, 0});
  CommandSet out;
  dm.decide({kickable.state(), nullptr, 50.0}, out);
  const auto* kick = std::get_if<Kick>(&out.body);
  ASSERT_NE(kick, nullptr);
  EXPECT_DOUBLE_EQ(kick->power, 33.0);
  EXPECT_EQ(dm.last_kick().category, KickDecision::Category::Shoot);
  EXPECT_EQ(dm.last_kick().target_unum, 2) << "the fixture reports its depth parameter (default 2)";
  EXPECT_FALSE(dm.last_kick_was_fallback());
  EXPECT_TRUE(out.turn_neck) << "view slot ran";

  const auto far = Scenario{}.self(7, {0, 0}).ball({20, 0});
  out.clear();
  dm.decide({far.state(), nullptr, 50.0}, out);
  const auto* dash = std::get_if<Dash>(&out.body);
  ASSERT_NE(dash, nullptr);
  EXPECT_DOUBLE_EQ(dash->power, 77.0);
  EXPECT_EQ(dm.stats(Slot::Kick).calls, 1u);
  EXPECT_EQ(dm.stats(Slot::Move).calls, 1u);
  EXPECT_EQ(dm.stats(Slot::View).calls, 2u);
}

// The view slot gets what the kick slot decided this cycle, and nothing on a move cycle.
TEST(PluginDecisionMaker, ViewSlotGetsThisCyclesKickDecision) {
  Fixture f;
  PluginRegistry reg = registry();
  PluginDecisionMaker dm(reg, f.role("[move]\nplugin = \"slow\"\n[move.params]\nsleep_ms = 0\n"
                                     "[kick]\nplugin = \"strict_params\"\n"
                                     "[view]\nplugin = \"fixture_view\"\n"),
                         7, nullptr);
  const auto holder = Scenario{}.self(7, {0, 0}, 0.0).ball({0.5, 0});
  CommandSet out;
  dm.decide({holder.state(), nullptr, 50.0}, out);
  ASSERT_TRUE(std::holds_alternative<Kick>(out.body));
  ASSERT_TRUE(out.turn_neck) << "the view got a kick decision";
  // The fixture view faces the kick's target x as degrees: the goal the fixture kick shoots at.
  EXPECT_NEAR(out.turn_neck->moment, dm.last_kick().target.x, 1e-9);
  EXPECT_NEAR(out.turn_neck->moment, 52.5, 1e-9);
  EXPECT_FALSE(out.change_view);

  const auto far = Scenario{}.self(7, {0, 0}).ball({20, 0});
  out.clear();
  dm.decide({far.state(), nullptr, 50.0}, out);
  ASSERT_TRUE(out.change_view);
  EXPECT_EQ(out.change_view->width, ViewWidth::Wide) << "move cycle: no kick decision";
  EXPECT_FALSE(out.turn_neck);
}

TEST(PluginDecisionMaker, ThrowingPluginFallsBackCountsAndKeepsPlaying) {
  Fixture f;
  PluginRegistry reg = registry();
  std::ostringstream log;
  PluginDecisionMaker dm(reg, f.role("[kick]\nplugin = \"throwing_decide\"\n"), 4, &log);
  const auto s = Scenario{}.self(4, {0, 0}).ball({0.5, 0});
  for (int i = 0; i < 3; ++i) {
    CommandSet out;
    dm.decide({s.state(), nullptr, 50.0}, out);
    const auto* kick = std::get_if<Kick>(&out.body);
    ASSERT_NE(kick, nullptr) << "fallback kicks";
    EXPECT_NEAR(kick->dir, 0.0, 1e-6) << "the plugin's abandoned kick (dir 90) must be dropped";
  }
  EXPECT_EQ(dm.stats(Slot::Kick).exceptions, 3u);
  EXPECT_EQ(dm.stats(Slot::Kick).fallbacks, 3u);
  EXPECT_TRUE(dm.last_kick_was_fallback());
  EXPECT_EQ(dm.last_kick().description, KickDescription::Clear);
  EXPECT_NE(log.str().find("player 4 role 'tester' kick slot: plugin 'throwing_decide' threw: boom at decide; using the fallback (1 so far)"),
            std::string::npos)
      << log.str();
}

TEST(PluginDecisionMaker, OverrunFallsBack) {
  Fixture f;
  PluginRegistry reg = registry();
  std::ostringstream log;
  PluginDecisionMaker dm(reg, f.role("[move]\nplugin = \"slow\"\nbudget_share = 0.5\n[move.params]\nsleep_ms = 30\n"), 8, &log);
  const auto s = Scenario{}.self(8, {0, 0}, 0.0).ball({20, 0});
  CommandSet out;
  dm.decide({s.state(), nullptr, 10.0}, out);  // 5 ms share, 30 ms taken
  EXPECT_EQ(dm.stats(Slot::Move).overruns, 1u);
  const auto* dash = std::get_if<Dash>(&out.body);
  ASSERT_NE(dash, nullptr) << "fallback goes for the ball (nearest)";
  EXPECT_NE(dash->power, 77.0) << "the slow plugin's dash must be dropped";
  EXPECT_NE(log.str().find("move slot: plugin 'slow' took"), std::string::npos) << log.str();
  EXPECT_NE(log.str().find("over its 5.000000 ms share; using the fallback"), std::string::npos) << log.str();
}

TEST(PluginDecisionMaker, FullstateRequestedWithoutFullstateIsReportedAtFirstCycle) {
  Fixture f;
  PluginRegistry reg = registry();
  std::ostringstream log;
  PluginDecisionMaker dm(reg, f.role("[kick]\nplugin = \"strict_params\"\nworld = \"fullstate\"\n"), 9, &log);
  const auto s = Scenario{}.self(9, {0, 0}).ball({0.5, 0});
  CommandSet out;
  dm.decide({s.state(), nullptr, 50.0}, out);
  EXPECT_EQ(dm.stats(Slot::Kick).fwm_missing, 1u);
  EXPECT_TRUE(std::holds_alternative<Kick>(out.body)) << "decided on the WM instead";
  EXPECT_NE(log.str().find("kick slot: asks for the fullstate world (" + f.role_file.string() +
                           ":3:9) but the server sends no fullstate"),
            std::string::npos)
      << log.str();
}

TEST(PluginDecisionMaker, EachSlotDecidesOnItsConfiguredWorld) {
  Fixture f;
  PluginRegistry reg = registry();
  PluginDecisionMaker dm(reg, f.role("[view]\nplugin = \"starter_view\"\nworld = \"fullstate\"\n"), 9, nullptr);
  // The noisy world has the ball ahead; the fullstate one at 90 degrees left: the neck follows the FWM.
  const auto wm = Scenario{}.self(9, {0, 0}).ball({20, 0});
  const auto fwm = Scenario{}.self(9, {0, 0}).ball({0, 20}).source(WorldSource::Fullstate);
  CommandSet out;
  dm.decide({wm.state(), &fwm.state(), 50.0}, out);
  ASSERT_TRUE(out.turn_neck);
  EXPECT_NEAR(out.turn_neck->moment, 90.0, 1e-6);
  EXPECT_EQ(dm.stats(Slot::View).fwm_missing, 0u);
}

TEST(PluginDecisionMaker, EmptyRoleUsesBuiltInFallbacks) {
  Fixture f;
  PluginRegistry reg = registry();
  PluginDecisionMaker dm(reg, f.role(""), 3, nullptr);
  const auto s = Scenario{}.self(3, {0, 0}, 90.0).ball({10, 0});
  CommandSet out;
  dm.decide({s.state(), nullptr, 50.0}, out);
  EXPECT_TRUE(std::holds_alternative<Turn>(out.body));
  EXPECT_EQ(dm.stats(Slot::Move).fallbacks, 1u);
}

// The kick observer (the dataset writer's hook) sees the plugin's decisions with the world the
// slot decided on, and never the fallback's kicks.
struct RecordingObserver : KickObserver {
  int calls = 0;
  int last_time = -1;
  KickDecision last;
  void on_kick(const agent::DecisionInput&, const WorldState& w, const KickDecision& d) noexcept override {
    ++calls;
    last_time = w.time;
    last = d;
  }
};

TEST(PluginDecisionMaker, KickObserverSeesPluginDecisionsNotFallbacks) {
  Fixture f;
  PluginRegistry reg = registry();
  RecordingObserver obs;
  PluginDecisionMaker good(reg, f.role("[kick]\nplugin = \"strict_params\"\n"), 7, nullptr);
  good.set_kick_observer(&obs);
  const auto kickable = Scenario{}.time(42).self(7, {0, 0}).ball({0.5, 0});
  CommandSet out;
  good.decide({kickable.state(), nullptr, 50.0}, out);
  EXPECT_EQ(obs.calls, 1);
  EXPECT_EQ(obs.last_time, 42);
  EXPECT_EQ(obs.last.category, KickCategory::Shoot);
  const auto far = Scenario{}.self(7, {0, 0}).ball({20, 0});
  good.decide({far.state(), nullptr, 50.0}, out);
  EXPECT_EQ(obs.calls, 1) << "no kick, no call";

  std::ostringstream log;
  PluginDecisionMaker bad(reg, f.role("[kick]\nplugin = \"throwing_decide\"\n"), 4, &log);
  bad.set_kick_observer(&obs);
  bad.decide({kickable.state(), nullptr, 50.0}, out);
  EXPECT_TRUE(bad.last_kick_was_fallback());
  EXPECT_EQ(obs.calls, 1) << "the fallback's kick is not the plugin's decision";
}

}  // namespace
