#pragma once
// Runs one decision of a plugin the way the player does, and returns what it decided:
//
//   FULLBACK_DECLARE_PLUGIN(kick, starter_kick);
//   auto d = fullback::testkit::run_decision(fullback_plugin_descriptor_kick_starter_kick(), {}, scenario);
//   EXPECT_EQ(d.kick->category, fullback::KickDecision::Category::Shoot);
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fullback/sdk/commands.h>
#include <fullback/sdk/plugin.h>
#include <fullback/testkit/scenario.h>

namespace fullback::testkit {

/// A PluginContext for tests: a role, a number and predictors registered by name.
class FULLBACK_SDK_API TestContext : public PluginContext {
 public:
  explicit TestContext(std::string role = "test", int unum = 1);
  ~TestContext() override;
  std::string_view role() const override { return role_; }
  int unum() const override { return unum_; }
  const Predictor* predictor(std::string_view name) const override;
  const WorldState* world(WorldSource source) const override;
  void add_predictor(std::string name, const Predictor& p);
  /// What world() returns for that source (the state must outlive the context's use).
  void set_world(WorldSource source, const WorldState* state);

 private:
  std::string role_;
  int unum_;
  const WorldState* worlds_[2] = {nullptr, nullptr};
  std::map<std::string, const Predictor*, std::less<>> predictors_;
};

/// Creates the plugin from its descriptor and checks, as the host does, that the descriptor
/// matches this SDK and that every key of `params` was read (throws ParamError otherwise).
/// The context must outlive the plugin.
FULLBACK_SDK_API std::unique_ptr<Plugin> create_plugin(const PluginDescriptor& d, const Params& params,
                                                       const PluginContext& ctx);

struct FULLBACK_SDK_API Decision {
  CommandSet commands;                  ///< what the player would send
  std::optional<KickDecision> kick;     ///< kick plugins
  std::optional<ViewDecision> view;     ///< view plugins
  std::vector<double> prediction;       ///< predictors
};

/// One decision of an existing plugin object on the scenario. A view plugin gets `kick` as the
/// kick slot's decision of this cycle (nullptr: the move slot played).
FULLBACK_SDK_API Decision decide_once(Plugin& plugin, const Scenario& scenario, const KickDecision* kick = nullptr);
/// create_plugin + decide_once.
FULLBACK_SDK_API Decision run_decision(const PluginDescriptor& d, const Params& params, const Scenario& scenario,
                                       const PluginContext* ctx = nullptr, const KickDecision* kick = nullptr);

/// Params from TOML text, named like the host names them ("kick plugin 'starter_kick'").
FULLBACK_SDK_API Params params_for(const PluginDescriptor& d, std::string_view toml_text,
                                   std::string_view source_name = "<test params>");

}  // namespace fullback::testkit
