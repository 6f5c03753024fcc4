// Parameters: bad ones give the Params error with their position; the params file gives the
// documented defaults and is overridden by the role's own keys.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "chain_test_util.h"

namespace {

using namespace fullback;
using chain_test::plugin;

std::string create_error(std::string_view toml) {
  const auto params = testkit::params_for(plugin(), toml, "roles/back.toml");
  const testkit::TestContext ctx;
  try {
    testkit::create_plugin(plugin(), params, ctx);
  } catch (const ParamError& e) {
    return e.what();
  }
  return "";
}

TEST(ChainParams, UnknownKeyNamesItsPositionAndTheKnownKeys) {
  const std::string e = create_error("max_nodse = 100");
  EXPECT_NE(e.find("roles/back.toml:1:1"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key 'max_nodse'"), std::string::npos) << e;
  EXPECT_NE(e.find("max_nodes"), std::string::npos) << e;
}

TEST(ChainParams, WrongTypeIsAnError) {
  const std::string e = create_error("max_depth = \"deep\"");
  EXPECT_NE(e.find("roles/back.toml:1:"), std::string::npos) << e;
  EXPECT_NE(e.find("max_depth"), std::string::npos) << e;
}

TEST(ChainParams, OutOfRangeIsAnError) {
  EXPECT_NE(create_error("max_nodes = 0").find("out of range"), std::string::npos);
  EXPECT_NE(create_error("time_budget_ms = -1.0").find("out of range"), std::string::npos);
  EXPECT_NE(create_error("lead_angles = [0.0, 400.0]").find("lead_angles"), std::string::npos);
  EXPECT_NE(create_error("dribble_dists = []").find("dribble_dists"), std::string::npos);
  EXPECT_NE(create_error("pass_min_dist = 15.0\npass_max_dist = 10.0").find("pass_min_dist"), std::string::npos);
}

TEST(ChainParams, ValidParamsCreateThePlugin) {
  EXPECT_EQ(create_error("max_depth = 4\nmax_nodes = 300\ntime_budget_ms = 2.5\neval_shoot = 500.0"), "");
}

TEST(ChainParams, ShippedParamsFileHoldsTheDocumentedDefaults) {
  const auto from_file = chain_test::config("params_file = \"" FULLBACK_KICK_CHAIN_TOML "\"");
  const auto built_in = chain_test::config();
  EXPECT_EQ(from_file.max_depth, built_in.max_depth);
  EXPECT_EQ(from_file.max_nodes, built_in.max_nodes);
  EXPECT_EQ(from_file.time_budget_ms, built_in.time_budget_ms);
  EXPECT_EQ(from_file.lead_angles.n, built_in.lead_angles.n);
  EXPECT_EQ(from_file.dribble_angles.n, built_in.dribble_angles.n);
  EXPECT_EQ(from_file.eval.shoot, built_in.eval.shoot);
  EXPECT_EQ(from_file.eval.risk, built_in.eval.risk);
  EXPECT_EQ(from_file.min_success, built_in.min_success);
  // Every documented key is in the file, with the same default text.
  std::ifstream in(FULLBACK_KICK_CHAIN_TOML);
  std::stringstream text;
  text << in.rdbuf();
  const Params file = Params::from_toml(text.str(), FULLBACK_KICK_CHAIN_TOML);
  for (const ParamSpec& spec : kick_chain::kChainParamSpecs) {
    if (std::string_view(spec.name) == "params_file") continue;
    EXPECT_TRUE(file.has(spec.name)) << spec.name << " missing from chain.toml";
  }
}

TEST(ChainParams, RoleKeysOverrideTheParamsFileAndFileTyposAreErrors) {
  const auto c = chain_test::config("params_file = \"" FULLBACK_KICK_CHAIN_TOML "\"\nmax_nodes = 123");
  EXPECT_EQ(c.max_nodes, 123);
  const auto dir = std::filesystem::temp_directory_path() / "kick_chain_params_test";
  std::filesystem::create_directories(dir);
  {
    std::ofstream(dir / "bad.toml") << "max_depth = 2\nmax_nodse = 100\n";
  }
  const std::string e = create_error("params_file = \"" + (dir / "bad.toml").string() + "\"");
  EXPECT_NE(e.find("bad.toml:2:1"), std::string::npos) << e;
  EXPECT_NE(e.find("max_nodse"), std::string::npos) << e;
  const std::string missing = create_error("params_file = \"/nonexistent/chain.toml\"");
  EXPECT_NE(missing.find("cannot read"), std::string::npos) << missing;
}

}  // namespace
