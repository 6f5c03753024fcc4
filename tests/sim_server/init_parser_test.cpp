#include <gtest/gtest.h>

#include <fullback/sim/server/init_parser.h>

namespace fullback::sim::server {
namespace {

TEST(InitParser, PlayerForms) {
  auto r = parse_player_init(std::string_view("(init TeamA (version 19) (goalie))\0", 36));
  ASSERT_TRUE(r.request);
  EXPECT_EQ(r.request->team, "TeamA");
  EXPECT_DOUBLE_EQ(r.request->version, 19);
  EXPECT_TRUE(r.request->goalie);
  r = parse_player_init("(init ProtoL)");
  ASSERT_TRUE(r.request);
  EXPECT_DOUBLE_EQ(r.request->version, 3);
  r = parse_player_init("(reconnect ProtoL 5)");
  ASSERT_TRUE(r.request);
  EXPECT_TRUE(r.request->reconnect);
  EXPECT_EQ(r.request->unum, 5);
}

TEST(InitParser, RecordedErrors) {
  // Replies of rcssserver 19 (protocol/v19_init_errors.txt).
  EXPECT_EQ(parse_player_init("(init)").error, "unknown_command");
  EXPECT_EQ(parse_player_init("(init ProtoL (version 19) (foo))").error, "illegal_command_form");
  EXPECT_EQ(parse_player_init("(init AVeryVeryLongTeamName (version 19))").error,
            "illegal_teamname_or_too_long_teamname");
  EXPECT_EQ(parse_player_init("(init ProtoL (version abc))").error, "illegal_command_form");
  EXPECT_EQ(parse_player_init("(hello)").error, "unknown_command");
  EXPECT_EQ(parse_player_init("(bye)").error, "unknown_command");
  EXPECT_EQ(parse_player_init("garbage").error, "unknown_command");
  EXPECT_TRUE(parse_player_init("(init ProtoL (version 99))").request);  // rejected later, by version
}

TEST(InitParser, CoachAndTrainer) {
  auto c = parse_coach_init("(init HeliosL (version 18))");
  ASSERT_TRUE(c.request);
  EXPECT_EQ(c.request->team, "HeliosL");
  EXPECT_DOUBLE_EQ(c.request->version, 18);
  c = parse_coach_init("(init HeliosL Coachy (version 19))");
  ASSERT_TRUE(c.request);
  EXPECT_EQ(c.request->coach_name, "Coachy");
  EXPECT_EQ(parse_coach_init("(init HeliosL (version x))").error, "illegal_command_form");
  auto t = parse_trainer_init("(init (version 19))");
  ASSERT_TRUE(t.request);
  EXPECT_DOUBLE_EQ(t.request->version, 19);
  EXPECT_EQ(parse_trainer_init("(look)").error, "unknown_command");
  EXPECT_TRUE(valid_team_name("Team_A-1+"));
  EXPECT_FALSE(valid_team_name("Team A"));
  EXPECT_FALSE(valid_team_name("0123456789abcdef"));
}

}  // namespace
}  // namespace fullback::sim::server
