#include "decision_maker_factory.h"

#include <iostream>

#include <fullback/agent/builtin_behaviour.h>
#include <fullback/plugin_host/team_decision_maker.h>

namespace fullback::player {

std::unique_ptr<agent::DecisionMaker> make_decision_maker(const agent::PlayerOptions& options, std::string& error) {
  if (!options.team_config.empty()) {
    // The role is chosen at the first cycle from the number the server assigned; every role's
    // plugins are loaded and checked here, before connecting.
    try {
      return std::make_unique<host::TeamDecisionMaker>(options.team_config, &std::cerr);
    } catch (const std::exception& e) {
      error = e.what();
      return nullptr;
    }
  }
  return std::make_unique<agent::BuiltinBehaviour>();
}

}  // namespace fullback::player
