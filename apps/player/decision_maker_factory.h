#pragma once
// Chooses the DecisionMaker a player runs with. Adding a configured one (e.g. the plugin
// host's, from --team-config) is one branch here.
#include <memory>
#include <string>

#include <fullback/agent/decision_maker.h>
#include <fullback/agent/player_options.h>

namespace fullback::player {

/// nullptr with `error` set when the options ask for something that cannot be built.
std::unique_ptr<agent::DecisionMaker> make_decision_maker(const agent::PlayerOptions& options, std::string& error);

}  // namespace fullback::player
