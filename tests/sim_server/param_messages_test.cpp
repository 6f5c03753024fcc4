#include <gtest/gtest.h>

#include <fullback/sim/server/param_messages.h>
#include <fullback/sim/server/server_config.h>

#include "fixture_util.h"

namespace fullback::sim::server {
namespace {

// The options the protocol fixtures were recorded with (fixtures README).
GameParams fixture_params() {
  const char* args[] = {"server::port=26600", "server::coach_port=26601", "server::olcoach_port=26602",
                        "server::coach_w_referee=true", "server::game_logging=false",
                        "server::text_logging=false", "player::random_seed=42"};
  std::string error;
  auto cfg = parse_server_args(args, error);
  EXPECT_TRUE(cfg) << error;
  return cfg ? cfg->params : GameParams{};
}

std::size_t entries(const std::string& msg) { return testing::top_level_items(msg).size(); }

class ParamMessages : public ::testing::TestWithParam<int> {};

TEST_P(ParamMessages, ServerParamMatchesRecording) {
  const int version = GetParam();
  const auto recorded = testing::received(version >= 19 ? "v19_init_player.txt" : "v18_init_player.txt", "(server_param ");
  ASSERT_EQ(recorded.size(), 1u);
  TextBuffer out;
  write_server_param(out, fixture_params().server, version);
  EXPECT_EQ(std::string(out.view()), recorded[0]);
  EXPECT_EQ(entries(std::string(out.view())), version >= 19 ? 200u : 196u);
}

TEST_P(ParamMessages, PlayerParamMatchesRecording) {
  const int version = GetParam();
  const auto recorded = testing::received(version >= 19 ? "v19_init_player.txt" : "v18_init_player.txt", "(player_param ");
  ASSERT_EQ(recorded.size(), 1u);
  TextBuffer out;
  write_player_param(out, fixture_params().player, 42);
  EXPECT_EQ(std::string(out.view()), recorded[0]);
  EXPECT_EQ(entries(std::string(out.view())), 29u);
}

TEST_P(ParamMessages, PlayerTypeMatchesRecording) {
  const int version = GetParam();
  const auto recorded = testing::received(version >= 19 ? "v19_init_player.txt" : "v18_init_player.txt", "(player_type ");
  ASSERT_EQ(recorded.size(), 18u);
  TextBuffer out;
  write_player_type(out, PlayerType{}, version);
  EXPECT_EQ(std::string(out.view()), recorded[0]);  // type 0 = defaults, exactly
  EXPECT_EQ(entries(std::string(out.view())), version >= 19 ? 30u : 26u);
  // Random types: same fields in the same order, numbers where numbers are.
  for (int id = 1; id < 18; ++id) {
    PlayerType t;
    t.id = id;
    t.player_decay = 0.459309;
    t.inertia_moment = 6.48271;
    t.dash_power_rate = 0.00516687;
    out.clear();
    write_player_type(out, t, version);
    EXPECT_EQ(testing::shape(out.view()), testing::shape(recorded[id]));
  }
}

INSTANTIATE_TEST_SUITE_P(Versions, ParamMessages, ::testing::Values(18, 19));

TEST(ServerConfig, OptionsAndErrors) {
  std::string error;
  const char* ok[] = {"server::synch_mode=true", "--server::half_time=15", "-player::random_seed=7", "--seed", "5",
                      "--max-cycles", "100", "server::fixed_teamname_l=\"Foo\""};
  auto cfg = parse_server_args(ok, error);
  ASSERT_TRUE(cfg) << error;
  EXPECT_TRUE(cfg->params.server.synch_mode);
  EXPECT_EQ(cfg->params.server.half_time, 15);
  EXPECT_EQ(cfg->params.player.random_seed, 7);
  EXPECT_EQ(cfg->seed, std::optional<std::uint64_t>(5));
  EXPECT_EQ(cfg->max_cycles, 100);
  EXPECT_EQ(cfg->params.server.fixed_teamname_l, "Foo");
  TextBuffer out;
  write_server_param(out, cfg->params.server, 19);
  EXPECT_NE(out.view().find("(synch_mode 1)"), std::string_view::npos);
  EXPECT_NE(out.view().find("(fixed_teamname_l \"Foo\")"), std::string_view::npos);

  const char* bad_name[] = {"server::no_such_param=1"};
  EXPECT_FALSE(parse_server_args(bad_name, error));
  EXPECT_NE(error.find("no_such_param"), std::string::npos);
  const char* bad_value[] = {"server::half_time=abc"};
  EXPECT_FALSE(parse_server_args(bad_value, error));
  EXPECT_NE(error.find("half_time"), std::string::npos);
  const char* bad_seed[] = {"--seed"};
  EXPECT_FALSE(parse_server_args(bad_seed, error));
  const char* unknown[] = {"--frobnicate"};
  EXPECT_FALSE(parse_server_args(unknown, error));
  EXPECT_NE(server_usage().find("--seed"), std::string::npos);
}

}  // namespace
}  // namespace fullback::sim::server
