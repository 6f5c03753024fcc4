#include "decision_maker_factory.h"

#include <fullback/agent/builtin_behaviour.h>

namespace fullback::player {

std::unique_ptr<agent::DecisionMaker> make_decision_maker(const agent::PlayerOptions& options, std::string& error) {
  if (!options.team_config.empty()) {
    error = "--team-config '" + options.team_config + "': configured teams are not available in this build";
    return nullptr;
  }
  return std::make_unique<agent::BuiltinBehaviour>();
}

}  // namespace fullback::player
