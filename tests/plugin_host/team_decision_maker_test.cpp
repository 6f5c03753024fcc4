// TeamDecisionMaker (fullback-player --team-config): checks every role at start, then runs the
// role of the number the server assigned.
#include <gtest/gtest.h>

#include <fullback/plugin_host/team_decision_maker.h>
#include <fullback/testkit/scenario.h>

#include "temp_dir.h"

namespace {

using namespace fullback;
using namespace fullback::host;

std::string team_file(const std::string& field_role) {
  std::string t = "[plugins]\npaths = [\"" FIXTURE_DIR "\", \"" FULLBACK_PLUGIN_DIR "\"]\n[roles]\n"
                  "keeper = { goalie = true, kick = { plugin = \"strict_params\", params = { power = 11 } } }\n"
                  "field = " + field_role + "\n[players]\n1 = \"keeper\"\n";
  for (int u = 2; u <= 11; ++u) t += std::to_string(u) + " = \"field\"\n";
  return t;
}

TEST(TeamDecisionMaker, PicksTheRoleOfTheAssignedNumberAtTheFirstCycle) {
  test::TempDir dir;
  const auto file = dir.write("team.toml", team_file("{ kick = { plugin = \"strict_params\", params = { power = 66 } } }"));
  TeamDecisionMaker dm(file, nullptr);
  EXPECT_EQ(dm.active(), nullptr);
  const auto s = testkit::Scenario{}.self(5, {0, 0}).ball({0.5, 0});
  CommandSet out;
  dm.decide({s.state(), nullptr, 50.0}, out);
  ASSERT_NE(dm.active(), nullptr);
  EXPECT_EQ(dm.unum(), 5);
  ASSERT_TRUE(std::holds_alternative<Kick>(out.body));
  EXPECT_DOUBLE_EQ(std::get<Kick>(out.body).power, 66.0) << "field role";

  TeamDecisionMaker keeper(file, nullptr, 1);
  const auto k = testkit::Scenario{}.self(1, {-50, 0}).ball({-49.5, 0});
  out.clear();
  keeper.decide({k.state(), nullptr, 50.0}, out);
  EXPECT_DOUBLE_EQ(std::get<Kick>(out.body).power, 11.0) << "keeper role";
}

TEST(TeamDecisionMaker, ABrokenRoleFailsAtStartNotInTheGame) {
  test::TempDir dir;
  const auto file = dir.write("team.toml", team_file("{ kick = { plugin = \"strict_params\", params = { power = 666 } } }"));
  try {
    TeamDecisionMaker dm(file, nullptr);
    FAIL();
  } catch (const PluginLoadError& e) {
    EXPECT_EQ(e.stage(), LoadStage::BadParams);
    EXPECT_NE(std::string(e.what()).find("team.toml:5:65: key 'power' for kick plugin 'strict_params' = 666 is out of range [0, 100]"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
