// Team and role files: what they give, and errors that point at file:line:column.
#include <gtest/gtest.h>

#include <fullback/plugin_host/plugin_decision_maker.h>
#include <fullback/team_config/team_config.h>

#include "temp_dir.h"

namespace {

using namespace fullback;
using namespace fullback::host;

const char* kPlayers = R"(
[players]
1 = "keeper"
2 = "field"
3 = "field"
4 = "field"
5 = "field"
6 = "field"
7 = "field"
8 = "field"
9 = "field"
10 = "field"
11 = "field"
)";

std::string team_with(const std::string& roles_and_more) {
  return "[team]\nname = \"Tester\"\n" + roles_and_more + kPlayers;
}

std::string config_error(const std::filesystem::path& file) {
  try {
    load_team_config(file);
  } catch (const ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no ConfigError for " << file;
  return {};
}

TEST(TeamConfig, ReadsTeamServerRolesAndResolvesPaths) {
  test::TempDir dir;
  dir.write("roles/field.toml", "[kick]\nplugin = \"strict_params\"\nworld = \"fullstate\"\n[kick.params]\npower = 80\n");
  const auto file = dir.write("teams/t.toml", team_with(R"(
[server]
host = "10.0.0.5"
port = 6100
protocol_version = 18
[plugins]
paths = ["../plugins", "/abs/dir"]
[log]
dir = "../logs"
[roles]
keeper = { goalie = true }
field = "../roles/field.toml"
)"));
  const TeamConfig cfg = load_team_config(file);
  EXPECT_EQ(cfg.team_name, "Tester");
  EXPECT_EQ(cfg.host, "10.0.0.5");
  EXPECT_EQ(cfg.port, 6100);
  EXPECT_EQ(cfg.protocol_version, 18);
  ASSERT_EQ(cfg.plugin_paths.size(), 2u);
  EXPECT_EQ(cfg.plugin_paths[0], (dir.path() / "plugins").lexically_normal());
  EXPECT_EQ(cfg.plugin_paths[1], "/abs/dir");
  EXPECT_EQ(cfg.log_dir, (dir.path() / "logs").lexically_normal());
  ASSERT_EQ(cfg.players.size(), 11u);
  EXPECT_EQ(cfg.start_order().front(), 1);
  const RoleConfig& field = cfg.role_of(5);
  ASSERT_TRUE(field.kick);
  EXPECT_EQ(field.kick->plugin, "strict_params");
  EXPECT_EQ(field.kick->world, WorldSource::Fullstate);
  EXPECT_EQ(field.kick->world_pos.str(), (dir.path() / "roles/field.toml").lexically_normal().string() + ":3:9");
  EXPECT_EQ(field.kick->params.get<double>("power"), 80.0);
  EXPECT_FALSE(field.move);
  EXPECT_TRUE(cfg.role_of(1).goalie);
}

TEST(TeamConfig, WorldsTableSetsTheDefaultPerSlot) {
  test::TempDir dir;
  const auto file = dir.write("t.toml", team_with(R"(
[worlds]
kick = "fullstate"
[roles]
keeper = { goalie = true, kick = { plugin = "a" }, move = { plugin = "b" } }
field = { kick = { plugin = "a", world = "noisy" } }
)"));
  const TeamConfig cfg = load_team_config(file);
  EXPECT_EQ(cfg.role_of(1).kick->world, WorldSource::Fullstate);
  EXPECT_EQ(cfg.role_of(1).move->world, WorldSource::Noisy);
  EXPECT_EQ(cfg.role_of(2).kick->world, WorldSource::Noisy);
}

TEST(TeamConfig, DatasetSection) {
  test::TempDir dir;
  const auto file = dir.write("teams/t.toml", team_with("[roles]\nkeeper = { goalie = true }\nfield = {}\n"
                                                          "[dataset]\ndir = \"../data\"\ntruth = true\nflush_rows = 16\nmatch = 4\n"));
  const TeamConfig cfg = load_team_config(file);
  EXPECT_TRUE(cfg.dataset.enabled) << "a [dataset] table is on unless it says enabled = false";
  EXPECT_EQ(cfg.dataset.dir, (dir.path() / "data").lexically_normal());
  EXPECT_TRUE(cfg.dataset.truth);
  EXPECT_EQ(cfg.dataset.flush_rows, 16);
  EXPECT_EQ(cfg.dataset.match, 4);
  EXPECT_FALSE(load_team_config(dir.write("teams/u.toml", team_with("[roles]\nkeeper = { goalie = true }\nfield = {}\n")))
                   .dataset.enabled)
      << "no [dataset]: off";
  const auto bad = dir.write("teams/b.toml", team_with("[roles]\nkeeper = { goalie = true }\nfield = {}\n"
                                                         "[dataset]\nflush_rows = 0\n"));
  EXPECT_EQ(config_error(bad), bad.string() + ":7:14: [dataset] flush_rows must be 1..100000");
  const auto typo = dir.write("teams/c.toml", team_with("[roles]\nkeeper = { goalie = true }\nfield = {}\n"
                                                          "[dataset]\ntruht = true\n"));
  EXPECT_EQ(config_error(typo), typo.string() + ":7:1: unknown key 'truht' in [dataset] (known: dir, enabled, flush_rows, match, truth)");
}

TEST(TeamConfig, UnknownKeyInTeamFile) {
  test::TempDir dir;
  const auto file = dir.write("t.toml", "[team]\nname = \"X\"\n[server]\nhost = \"h\"\n  prot = 6000\n");
  EXPECT_EQ(config_error(file), file.string() + ":5:3: unknown key 'prot' in [server] (known: coach_port, host, port, protocol_version)");
}

TEST(TeamConfig, UnknownKeyInRoleSlot) {
  test::TempDir dir;
  dir.write("field.toml", "[kick]\nplugin = \"strict_params\"\nwrld = \"noisy\"\n");
  const auto file = dir.write("t.toml", team_with("[roles]\nkeeper = { goalie = true }\nfield = \"field.toml\"\n"));
  EXPECT_EQ(config_error(file), (dir.path() / "field.toml").string() +
                                    ":3:1: unknown key 'wrld' in [kick] of role 'field' (known: budget_share, params, plugin, world)");
}

TEST(TeamConfig, WrongTypes) {
  test::TempDir dir;
  auto file = dir.write("a.toml", "[server]\nport = \"6000\"\n");
  EXPECT_EQ(config_error(file), file.string() + ":2:8: 'port' in [server] must be an integer");
  file = dir.write("b.toml", team_with("[roles]\nkeeper = { goalie = true }\nfield = { view = { plugin = \"v\", world = \"full\" } }\n"));
  EXPECT_EQ(config_error(file), file.string() + ":5:42: world in [view] of role 'field' must be \"noisy\" or \"fullstate\", got \"full\"");
}

TEST(TeamConfig, SyntaxErrorHasPosition) {
  test::TempDir dir;
  const auto file = dir.write("t.toml", "[team]\nname = \"X\n");
  const auto msg = config_error(file);
  EXPECT_EQ(msg.rfind(file.string() + ":2:", 0), 0u) << msg;
}

TEST(TeamConfig, PlayersMustNameKnownRolesAndBeEleven) {
  test::TempDir dir;
  auto file = dir.write("t.toml", "[roles]\nkeeper = { goalie = true }\nfield = {}\n[players]\n1 = \"keeper\"\n2 = \"wing\"\n");
  EXPECT_EQ(config_error(file), file.string() + ":6:5: player 2 has role 'wing', which is not in [roles] (known: field, keeper)");
  file = dir.write("u.toml", "[roles]\nkeeper = { goalie = true }\n[players]\n1 = \"keeper\"\n");
  EXPECT_EQ(config_error(file), file.string() + ":3:1: [players] must list all 11 players, found 1");
  file = dir.write("v.toml", "[roles]\nkeeper = { goalie = true }\n[players]\n12 = \"keeper\"\n");
  EXPECT_EQ(config_error(file), file.string() + ":4:6: [players] keys are shirt numbers 1..11, got '12'");
}

TEST(TeamConfig, MissingRoleFile) {
  test::TempDir dir;
  const auto file = dir.write("t.toml", team_with("[roles]\nkeeper = { goalie = true }\nfield = \"nope.toml\"\n"));
  EXPECT_EQ(config_error(file), file.string() + ":5:9: file not found: " + (dir.path() / "nope.toml").string());
}

TEST(TeamConfig, MissingPluginNamesTheConfigLine) {
  test::TempDir dir;
  const auto role_file = dir.write("field.toml", "[move]\nplugin = \"starter_positioning\"\n\n[kick]\nplugin = \"nosuch\"\n");
  const RoleConfig role = load_role_file(role_file, "field");
  PluginRegistry reg({.search_dirs = {FIXTURE_DIR}, .unload = false, .add_default_dirs = false});
  try {
    PluginDecisionMaker dm(reg, role, 7, nullptr);
    FAIL();
  } catch (const PluginLoadError& e) {
    EXPECT_EQ(e.stage(), LoadStage::NotFound);
    // The move plugin is not in the fixture dir either; it is the first slot to fail.
    EXPECT_EQ(std::string(e.what()), role_file.string() +
                                         ":2:10: move plugin 'starter_positioning': fullback-move-starter_positioning.so: "
                                         "no move plugin 'starter_positioning' (searched: " FIXTURE_DIR ")");
  }
  const auto role_file2 = dir.write("field2.toml", "[kick]\nplugin = \"nosuch\"\n");
  try {
    PluginDecisionMaker dm(reg, load_role_file(role_file2, "field"), 7, nullptr);
    FAIL();
  } catch (const PluginLoadError& e) {
    EXPECT_EQ(std::string(e.what()), role_file2.string() + ":2:10: kick plugin 'nosuch': fullback-kick-nosuch.so: no kick plugin "
                                                           "'nosuch' (searched: " FIXTURE_DIR ")");
  }
}

TEST(TeamConfig, BadPluginParamsInRoleFileNameTheirLine) {
  test::TempDir dir;
  const auto role_file = dir.write("back.toml", "[kick]\nplugin = \"strict_params\"\n[kick.params]\ndepth = 2\n  powr = 80\n");
  PluginRegistry reg({.search_dirs = {FIXTURE_DIR}, .unload = false, .add_default_dirs = false});
  try {
    PluginDecisionMaker dm(reg, load_role_file(role_file, "back"), 2, nullptr);
    FAIL();
  } catch (const PluginLoadError& e) {
    EXPECT_EQ(e.stage(), LoadStage::BadParams);
    EXPECT_EQ(std::string(e.what()), role_file.string() + ":5:3: unknown key 'powr' for kick plugin 'strict_params' (known: power, depth)");
  }
}

}  // namespace
