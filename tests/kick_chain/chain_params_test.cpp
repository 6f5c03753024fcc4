// Parameters: bad ones give the Params error with their position; the params file gives the
// documented defaults and is overridden by the role's own keys.
#include <gtest/gtest.h>

#include <charconv>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <variant>

#include "chain_test_util.h"

namespace {

using namespace fullback;
using chain_test::plugin;

// A TOML value as text (floats keep a '.', so they read back as floats).
std::string toml_text(const ParamValueData& d) {
  auto real = [](double x) {
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, x);
    std::string t(buf, r.ptr);
    if (t.find_first_of(".eEn") == std::string::npos) t += ".0";
    return t;
  };
  if (const bool* b = std::get_if<bool>(&d)) return *b ? "true" : "false";
  if (const std::int64_t* i = std::get_if<std::int64_t>(&d)) return std::to_string(*i);
  if (const double* x = std::get_if<double>(&d)) return real(*x);
  if (const std::string* str = std::get_if<std::string>(&d)) return "\"" + *str + "\"";
  std::string t = "[";
  for (double x : std::get<std::vector<double>>(d)) t += (t.size() > 1 ? ", " : "") + real(x);
  return t + "]";
}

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

// One default per key, in the parameter table, from which ChainConfig's initialisers,
// from_params' fallbacks and the documented kChainParamSpecs are made; chain.toml writes it
// again: they agree for every key.
TEST(ChainParams, EveryKeysDefaultAgreesInTheStructTheReaderTheDocsAndTheFile) {
  using kick_chain::ChainConfig;
  const ChainConfig read_empty = ChainConfig::from_params(testkit::params_for(plugin(), ""));
  ChainConfig initialised;  // the sample lists as read, so that only the rest is compared below
  for (auto list : {&ChainConfig::pass_end_speeds, &ChainConfig::lead_dists, &ChainConfig::lead_angles,
                    &ChainConfig::through_dists, &ChainConfig::dribble_dists, &ChainConfig::dribble_angles}) {
    EXPECT_GT((read_empty.*list).n, 0);
    initialised.*list = read_empty.*list;
  }
  EXPECT_TRUE(read_empty == initialised) << "from_params' fallbacks differ from ChainConfig's initialisers";
  std::ifstream in(FULLBACK_KICK_CHAIN_TOML);
  std::stringstream text;
  text << in.rdbuf();
  const Params file = Params::from_toml(text.str(), FULLBACK_KICK_CHAIN_TOML);
  int checked = 0;
  for (const ParamSpec& spec : kick_chain::kChainParamSpecs) {
    const std::string key(spec.name);
    if (key == "params_file") continue;
    // The documented default, read as the role's value, changes nothing.
    const std::string documented = key + " = " + std::string(spec.default_text);
    EXPECT_TRUE(ChainConfig::from_params(testkit::params_for(plugin(), documented)) == read_empty)
        << key << ": the documented default " << spec.default_text << " is not the built-in one";
    // The file's value, read alone, changes nothing either.
    ASSERT_TRUE(file.has(key)) << key << " missing from chain.toml";
    const ParamValue* v = file.find(key);
    ASSERT_NE(v, nullptr);
    const std::string from_file = key + " = " + toml_text(v->data);
    EXPECT_TRUE(ChainConfig::from_params(testkit::params_for(plugin(), from_file)) == read_empty)
        << key << ": chain.toml says " << toml_text(v->data) << ", the built-in default differs";
    ++checked;
  }
  EXPECT_EQ(checked + 1, static_cast<int>(kick_chain::kChainParamSpecs.size()));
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
