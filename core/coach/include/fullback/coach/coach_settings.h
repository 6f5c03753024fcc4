#pragma once
// Everything the online coach is told before it connects: the team, each player's role and
// what that role wants from its type, the choosing order and the tired-substitution rule.
#include <array>
#include <string>

#include <fullback/coach/type_choice.h>

namespace fullback::host {
struct TeamConfig;
}

namespace fullback::coach {

struct CoachSettings {
  std::string team_name = "Fullback";
  std::array<std::string, 12> role{};   ///< role names by shirt number, for the log lines
  std::array<bool, 12> goalie{};        ///< the goalie is never substituted as tired
  ChoiceSettings choice;
  bool substitute_tired = true;
  double tired_distance = 1500.0;       ///< metres run since the last change
  int substitute_from_cycle = 3000;
};

/// From a loaded team file: its [players] roles and its [coach] section.
CoachSettings settings_from_team(const host::TeamConfig& team);
/// Without a team file: the 4-3-3 of config/teams (1 goalie, 2-5 defenders, 6-8 midfielders,
/// 9-11 forwards): forwards want speed, defenders and midfielders stamina, the goalie type 0.
CoachSettings default_settings(std::string team_name);

/// When no order is configured: the Default players (the goalie keeps type 0), then Speed, then
/// Stamina, each group from the highest number down (wings and forwards carry the high numbers).
std::vector<int> default_order(const std::array<TypeWant, 12>& want);

}  // namespace fullback::coach
