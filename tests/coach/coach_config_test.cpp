// The team file's [coach] section: what it gives the coach, and errors at file:line:column.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <unistd.h>

#include <fullback/coach/coach_options.h>
#include <fullback/coach/coach_settings.h>
#include <fullback/team_config/team_config.h>

namespace fullback::coach {
namespace {

namespace fs = std::filesystem;

class TeamFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("fullback-coach-config-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& coach) {
    const fs::path p = dir_ / "team.toml";
    std::ofstream(p) << "[team]\nname = \"Tester\"\n[roles]\nkeeper = { goalie = true }\nback = {}\nwing = {}\n"
                        "[players]\n1 = \"keeper\"\n2 = \"back\"\n3 = \"back\"\n4 = \"back\"\n5 = \"back\"\n6 = \"back\"\n"
                        "7 = \"wing\"\n8 = \"back\"\n9 = \"back\"\n10 = \"back\"\n11 = \"wing\"\n"
                     << coach;
    return p;
  }
  std::string error(const std::string& coach) {
    const fs::path p = write(coach);
    try {
      host::load_team_config(p);
    } catch (const host::ConfigError& e) {
      return e.what();
    }
    ADD_FAILURE() << "no error for\n" << coach;
    return {};
  }
  fs::path dir_;
};

TEST_F(TeamFile, NoCoachSectionGivesTheDefaults) {
  const auto team = host::load_team_config(write(""));
  EXPECT_TRUE(team.coach.enabled);
  const CoachSettings s = settings_from_team(team);
  EXPECT_EQ(s.team_name, "Tester");
  EXPECT_EQ(s.choice.want[1], TypeWant::Default);  // the goalie role
  EXPECT_EQ(s.choice.want[7], TypeWant::Stamina);
  EXPECT_EQ(s.choice.order.front(), 1);
  EXPECT_EQ(s.role[7], "wing");
  EXPECT_TRUE(s.goalie[1]);
  EXPECT_FALSE(s.goalie[2]);
}

TEST_F(TeamFile, CoachSectionSetsWantsOrderAndSubstitutions) {
  const auto team = host::load_team_config(write(R"(
[coach]
enabled = false
order = [11, 7]
speed_tolerance = 0.02
kick_weight = 2
substitute_tired = false
tired_distance = 800
substitute_from_cycle = 1500
[coach.wants]
wing = "speed"
keeper = "stamina"
)"));
  EXPECT_FALSE(team.coach.enabled);
  const CoachSettings s = settings_from_team(team);
  EXPECT_EQ(s.choice.want[7], TypeWant::Speed);
  EXPECT_EQ(s.choice.want[11], TypeWant::Speed);
  EXPECT_EQ(s.choice.want[1], TypeWant::Stamina);
  EXPECT_EQ(s.choice.want[2], TypeWant::Stamina);
  ASSERT_EQ(s.choice.order.size(), 11u);
  EXPECT_EQ(s.choice.order[0], 11);
  EXPECT_EQ(s.choice.order[1], 7);
  EXPECT_EQ(s.choice.order[2], 1);
  EXPECT_DOUBLE_EQ(s.choice.speed_tolerance, 0.02);
  EXPECT_DOUBLE_EQ(s.choice.kick_weight, 2.0);
  EXPECT_FALSE(s.substitute_tired);
  EXPECT_DOUBLE_EQ(s.tired_distance, 800);
  EXPECT_EQ(s.substitute_from_cycle, 1500);
}

TEST_F(TeamFile, ErrorsNameFileLineAndColumn) {
  const std::string file = (dir_ / "team.toml").string();
  // The [coach] header is line 19 of the written file.
  EXPECT_EQ(error("[coach]\nenable = true\n").rfind(file + ":20:1: unknown key 'enable' in [coach]", 0), 0u)
      << error("[coach]\nenable = true\n");
  EXPECT_NE(error("[coach]\norder = [11, 12]\n").find(file + ":20:14: [coach] order must hold shirt numbers 1..11"), std::string::npos);
  EXPECT_NE(error("[coach]\norder = [3, 3]\n").find("order lists 3 twice"), std::string::npos);
  EXPECT_NE(error("[coach]\nspeed_tolerance = -1\n").find(file + ":20:19: [coach] speed_tolerance must be in [0, 1]"), std::string::npos);
  EXPECT_NE(error("[coach]\ntired_distance = \"far\"\n").find("'tired_distance' in [coach] must be a number"), std::string::npos);
  EXPECT_NE(error("[coach]\nsubstitute_from_cycle = -3\n").find("substitute_from_cycle must be in [0, 1000000]"), std::string::npos);
  EXPECT_NE(error("[coach.wants]\nstriker = \"speed\"\n").find(file + ":20:11: [coach.wants] names role 'striker', which is not in [roles]"),
            std::string::npos)
      << error("[coach.wants]\nstriker = \"speed\"\n");
  EXPECT_NE(error("[coach.wants]\nwing = \"fast\"\n").find("[coach.wants] wing must be \"speed\", \"stamina\" or \"default\""), std::string::npos);
  EXPECT_NE(error("[coach]\nwants = 3\n").find(file + ":20:9: 'wants' in [coach] must be a table"), std::string::npos);
}

TEST(CoachOptions, ParsesAndRejectsWithTheOptionsName) {
  const std::vector<std::string_view> ok = {"--team-config", "t.toml", "--port=6102", "--host", "h", "--version", "18", "--quiet"};
  const auto p = parse_coach_options(ok);
  ASSERT_EQ(p.outcome, ParsedCoachOptions::Outcome::Run) << p.error;
  EXPECT_EQ(p.options.team_file, "t.toml");
  EXPECT_EQ(p.options.port, 6102);
  EXPECT_EQ(p.options.host, "h");
  EXPECT_DOUBLE_EQ(p.options.version, 18);
  EXPECT_TRUE(p.options.quiet);
  const auto bad = [](std::vector<std::string_view> a) { return parse_coach_options(a).error; };
  EXPECT_NE(bad({"--port", "70000"}).find("--port must be 1..65535"), std::string::npos);
  EXPECT_NE(bad({"--port"}).find("--port needs a value"), std::string::npos);
  EXPECT_NE(bad({"--version", "x"}).find("--version must be 5..19"), std::string::npos);
  EXPECT_NE(bad({"--frobnicate"}).find("unknown option '--frobnicate'"), std::string::npos);
  EXPECT_NE(bad({"--server-wait", "0"}).find("--server-wait must be seconds"), std::string::npos);
  const std::vector<std::string_view> help = {"--help"};
  EXPECT_EQ(parse_coach_options(help).outcome, ParsedCoachOptions::Outcome::Help);
}

}  // namespace
}  // namespace fullback::coach
