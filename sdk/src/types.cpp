#include <fullback/sdk/types.h>

#include <array>

namespace fullback {

namespace {
constexpr std::array<std::string_view, static_cast<std::size_t>(PlayMode::Count_)> kPlayModeNames = {
    "before_kick_off", "time_over", "play_on", "kick_off_l", "kick_off_r", "kick_in_l", "kick_in_r",
    "free_kick_l", "free_kick_r", "corner_kick_l", "corner_kick_r", "goal_kick_l", "goal_kick_r",
    "goal_l", "goal_r", "drop_ball", "offside_l", "offside_r", "penalty_kick_l", "penalty_kick_r",
    "first_half_over", "pause", "human_judge", "foul_charge_l", "foul_charge_r", "foul_push_l",
    "foul_push_r", "foul_multiple_attack_l", "foul_multiple_attack_r", "foul_ballout_l",
    "foul_ballout_r", "back_pass_l", "back_pass_r", "free_kick_fault_l", "free_kick_fault_r",
    "catch_fault_l", "catch_fault_r", "indirect_free_kick_l", "indirect_free_kick_r", "penalty_setup_l",
    "penalty_setup_r", "penalty_ready_l", "penalty_ready_r", "penalty_taken_l", "penalty_taken_r",
    "penalty_miss_l", "penalty_miss_r", "penalty_score_l", "penalty_score_r", "illegal_defense_l",
    "illegal_defense_r", "goalie_catch_ball_l", "goalie_catch_ball_r"};
}  // namespace

std::string_view play_mode_name(PlayMode m) {
  const auto i = static_cast<std::size_t>(m);
  return i < kPlayModeNames.size() ? kPlayModeNames[i] : std::string_view{"unknown"};
}

std::optional<PlayMode> parse_play_mode(std::string_view name) {
  for (std::size_t i = 0; i < kPlayModeNames.size(); ++i)
    if (kPlayModeNames[i] == name) return static_cast<PlayMode>(i);
  return std::nullopt;
}

Side play_mode_side(PlayMode m) {
  const std::string_view n = play_mode_name(m);
  if (n.size() > 2 && n[n.size() - 2] == '_') {
    if (n.back() == 'l') return Side::Left;
    if (n.back() == 'r') return Side::Right;
  }
  return Side::Neutral;
}

std::string_view view_width_name(ViewWidth w) {
  switch (w) {
    case ViewWidth::Narrow: return "narrow";
    case ViewWidth::Normal: return "normal";
    case ViewWidth::Wide: return "wide";
  }
  return "normal";
}

std::optional<ViewWidth> parse_view_width(std::string_view name) {
  if (name == "narrow") return ViewWidth::Narrow;
  if (name == "normal") return ViewWidth::Normal;
  if (name == "wide") return ViewWidth::Wide;
  return std::nullopt;
}

}  // namespace fullback
