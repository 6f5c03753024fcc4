// The role files shipped for the formation plugin build from the real plugins and decide.
#include <gtest/gtest.h>

#include <fullback/plugin_host/plugin_decision_maker.h>
#include <fullback/team_config/team_config.h>
#include <fullback/testkit/scenario.h>

namespace {

using namespace fullback;
using namespace fullback::host;

class FormationRole : public ::testing::TestWithParam<const char*> {};

TEST_P(FormationRole, BuildsAndDecides) {
  const RoleConfig role = load_role_file(std::string(FULLBACK_ROLES_DIR "/") + GetParam() + ".toml", GetParam());
  ASSERT_TRUE(role.move && role.view);
  PluginRegistry reg({.search_dirs = {FULLBACK_PLUGIN_DIR}, .unload = false, .add_default_dirs = false});
  const int unum = role.goalie ? 1 : 6;
  PluginDecisionMaker dm(reg, role, unum, nullptr);
  for (int t = 1; t <= 3; ++t) {
    auto s = testkit::Scenario{}.time(t).self(unum, {-30, 0}).ball({10, 5}).teammate(9, {9, 5}).opponent(4, {12, 6});
    if (role.goalie) s.goalie();
    CommandSet out;
    dm.decide({s.state(), nullptr, 1000.0}, out);
    EXPECT_TRUE(out.has_body());
    EXPECT_TRUE(out.turn_neck.has_value());
  }
  for (Slot slot : {Slot::Move, Slot::Kick, Slot::View}) EXPECT_EQ(dm.stats(slot).exceptions, 0u);
}

INSTANTIATE_TEST_SUITE_P(Config, FormationRole,
                         ::testing::Values("formation_goalie", "formation_defender", "formation_midfielder",
                                           "formation_forward", "default_goalie", "default_defender",
                                           "default_midfielder", "default_forward"));

// Two teams of one name cannot play each other: the server refuses the second team's players
// ("team full") and the first plays alone, which once looked like a strong left-side bias
// (6-16 : 0). The default team must not share its name with the starter team it is measured on.
TEST(ShippedTeams, DefaultAndStarterHaveDifferentNames) {
  const TeamConfig def = load_team_config(FULLBACK_ROLES_DIR "/../teams/default.toml");
  const TeamConfig starter = load_team_config(FULLBACK_ROLES_DIR "/../teams/starter.toml");
  EXPECT_NE(def.team_name, starter.team_name);
}

}  // namespace
