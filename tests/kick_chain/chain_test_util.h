#pragma once
// Shared helpers of the chain tests: the plugin descriptor, a planner on a scenario, a readable
// description of the chosen chain for failure messages.
#include <string>

#include <fullback/kick_chain/chain_search.h>
#include <fullback/sdk/plugin.h>
#include <fullback/testkit/run_decision.h>
#include <fullback/testkit/scenario.h>

FULLBACK_DECLARE_PLUGIN(kick, chain);

namespace chain_test {

inline const fullback::PluginDescriptor& plugin() { return fullback_plugin_descriptor_kick_chain(); }

/// Behaviour tests must not depend on how busy the machine is: unless a test sets it, the wall
/// clock budget is the largest allowed, so the node budget ends the search.
inline std::string untimed(std::string_view toml) {
  std::string t(toml);
  if (t.find("time_budget_ms") == std::string::npos) t += "\ntime_budget_ms = 80.0";
  return t;
}
inline fullback::Params params(std::string_view toml = "") { return fullback::testkit::params_for(plugin(), untimed(toml)); }
inline fullback::kick_chain::ChainConfig config(std::string_view toml = "") {
  return fullback::kick_chain::ChainConfig::from_params(params(toml));
}

/// "direct pass->9 (p 0.98) | shoot (p 0.93) value 250.1"
inline std::string describe(const fullback::kick_chain::ChainSearch& s) {
  using namespace fullback::kick_chain;
  const ChainPath p = s.path_to(s.best());
  std::string out;
  for (int i = 0; i < p.length; ++i) {
    const ChainAction& a = *p.actions[static_cast<std::size_t>(i)];
    if (i) out += " | ";
    out += action_kind_name(a.kind);
    out += "->" + std::to_string(a.to) + " (" + std::to_string(a.target.x) + "," + std::to_string(a.target.y) +
           ") p " + std::to_string(a.success);
  }
  if (p.length == 0) out = "(root)";
  return out + " value " + std::to_string(s.best_value()) + " root " + std::to_string(s.root_value()) +
         " nodes " + std::to_string(s.stats().nodes_evaluated);
}

}  // namespace chain_test
