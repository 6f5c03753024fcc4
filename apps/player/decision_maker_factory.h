#pragma once
// Chooses the DecisionMaker a player runs with: the plugin host's, from --team-config or, without
// it, from the default team file (config/teams/default.toml of the source tree, or the installed
// copy). There is no other behaviour: a player always plays a plugin configuration, and the
// host's per-slot fallbacks are the safety net when a plugin fails.
#include <memory>
#include <string>

#include <fullback/agent/decision_maker.h>
#include <fullback/agent/player_options.h>

namespace fullback::player {

/// nullptr with `error` set when the options ask for something that cannot be built.
std::unique_ptr<agent::DecisionMaker> make_decision_maker(const agent::PlayerOptions& options, std::string& error);

/// The team file a player without --team-config plays: the first of the source tree's and the
/// installed config/teams/default.toml that exists; empty when neither does.
std::string default_team_file();

}  // namespace fullback::player
