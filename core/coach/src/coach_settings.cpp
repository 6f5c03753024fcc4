#include <fullback/coach/coach_settings.h>

#include <algorithm>

#include <fullback/team_config/team_config.h>

namespace fullback::coach {

std::vector<int> default_order(const std::array<TypeWant, 12>& want) {
  std::vector<int> order, speed, stamina;
  for (int u = 11; u >= 1; --u)
    if (want[static_cast<std::size_t>(u)] == TypeWant::Default) order.push_back(u);
  for (int u = 11; u >= 1; --u)
    if (want[static_cast<std::size_t>(u)] == TypeWant::Speed) speed.push_back(u);
  for (int u = 1; u <= 11; ++u)
    if (want[static_cast<std::size_t>(u)] == TypeWant::Stamina) stamina.push_back(u);
  for (std::size_t i = 0; i < std::max(speed.size(), stamina.size()); ++i) {
    if (i < speed.size()) order.push_back(speed[i]);
    if (i < stamina.size()) order.push_back(stamina[i]);
  }
  return order;
}

CoachSettings settings_from_team(const host::TeamConfig& team) {
  CoachSettings s;
  s.team_name = team.team_name;
  const host::CoachConfig& c = team.coach;
  for (const auto& p : team.players) {
    if (p.unum < 1 || p.unum > 11) continue;
    const auto u = static_cast<std::size_t>(p.unum);
    s.role[u] = p.role;
    const auto role = team.roles.find(p.role);
    s.goalie[u] = role != team.roles.end() && role->second.goalie;
    TypeWant want = s.goalie[u] ? TypeWant::Default : TypeWant::Stamina;
    if (const auto w = c.wants.find(p.role); w != c.wants.end())
      want = w->second == host::CoachWant::Speed ? TypeWant::Speed
             : w->second == host::CoachWant::Stamina ? TypeWant::Stamina : TypeWant::Default;
    s.choice.want[u] = want;
  }
  s.choice.order = full_order(c.order.empty() ? default_order(s.choice.want) : c.order);
  s.choice.speed_tolerance = c.speed_tolerance;
  s.choice.stamina_weight = c.stamina_weight;
  s.choice.kick_weight = c.kick_weight;
  s.choice.speed_weight = c.speed_weight;
  s.substitute_tired = c.substitute_tired;
  s.tired_distance = c.tired_distance;
  s.substitute_from_cycle = c.substitute_from_cycle;
  return s;
}

CoachSettings default_settings(std::string team_name) {
  CoachSettings s;
  s.team_name = std::move(team_name);
  for (int u = 1; u <= 11; ++u) {
    const auto i = static_cast<std::size_t>(u);
    s.role[i] = u == 1 ? "goalie" : u <= 5 ? "defender" : u <= 8 ? "midfielder" : "forward";
    s.goalie[i] = u == 1;
    s.choice.want[i] = u == 1 ? TypeWant::Default : u >= 9 ? TypeWant::Speed : TypeWant::Stamina;
  }
  s.choice.order = full_order(default_order(s.choice.want));
  return s;
}

}  // namespace fullback::coach
