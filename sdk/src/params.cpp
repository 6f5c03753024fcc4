#include <fullback/sdk/params.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace fullback {

const std::array<ParamEntry<ServerParams>, 200>& server_param_table() {
  static const std::array<ParamEntry<ServerParams>, 200> table{{
      {"audio_cut_dist", ParamKind::Double, 7, "50", &ServerParams::audio_cut_dist},
      {"auto_mode", ParamKind::Bool, 9, "0", &ServerParams::auto_mode},
      {"back_dash_rate", ParamKind::Double, 13, "0.7", &ServerParams::back_dash_rate},
      {"back_passes", ParamKind::Bool, 8, "1", &ServerParams::back_passes},
      {"ball_accel_max", ParamKind::Double, 7, "2.7", &ServerParams::ball_accel_max},
      {"ball_decay", ParamKind::Double, 7, "0.94", &ServerParams::ball_decay},
      {"ball_rand", ParamKind::Double, 7, "0.05", &ServerParams::ball_rand},
      {"ball_size", ParamKind::Double, 7, "0.085", &ServerParams::ball_size},
      {"ball_speed_max", ParamKind::Double, 7, "3", &ServerParams::ball_speed_max},
      {"ball_stuck_area", ParamKind::Double, 11, "3", &ServerParams::ball_stuck_area},
      {"ball_weight", ParamKind::Double, 7, "0.2", &ServerParams::ball_weight},
      {"catch_ban_cycle", ParamKind::Int, 7, "5", &ServerParams::catch_ban_cycle},
      {"catch_probability", ParamKind::Double, 7, "1", &ServerParams::catch_probability},
      {"catchable_area_l", ParamKind::Double, 7, "1.2", &ServerParams::catchable_area_l},
      {"catchable_area_w", ParamKind::Double, 7, "1", &ServerParams::catchable_area_w},
      {"ckick_margin", ParamKind::Double, 7, "1", &ServerParams::ckick_margin},
      {"clang_advice_win", ParamKind::Int, 7, "1", &ServerParams::clang_advice_win},
      {"clang_define_win", ParamKind::Int, 7, "1", &ServerParams::clang_define_win},
      {"clang_del_win", ParamKind::Int, 8, "1", &ServerParams::clang_del_win},
      {"clang_info_win", ParamKind::Int, 7, "1", &ServerParams::clang_info_win},
      {"clang_mess_delay", ParamKind::Int, 7, "50", &ServerParams::clang_mess_delay},
      {"clang_mess_per_cycle", ParamKind::Int, 7, "1", &ServerParams::clang_mess_per_cycle},
      {"clang_meta_win", ParamKind::Int, 7, "1", &ServerParams::clang_meta_win},
      {"clang_rule_win", ParamKind::Int, 8, "1", &ServerParams::clang_rule_win},
      {"clang_win_size", ParamKind::Int, 7, "300", &ServerParams::clang_win_size},
      {"coach", ParamKind::Bool, 7, "0", &ServerParams::coach},
      {"coach_port", ParamKind::Int, 8, "6001", &ServerParams::coach_port},
      {"coach_w_referee", ParamKind::Bool, 7, "0", &ServerParams::coach_w_referee},
      {"connect_wait", ParamKind::Int, 9, "300", &ServerParams::connect_wait},
      {"control_radius", ParamKind::Double, 7, "2", &ServerParams::control_radius},
      {"dash_angle_step", ParamKind::Double, 13, "1", &ServerParams::dash_angle_step},
      {"dash_power_rate", ParamKind::Double, 7, "0.006", &ServerParams::dash_power_rate},
      {"dist_noise_rate", ParamKind::Double, 19, "0.0125", &ServerParams::dist_noise_rate},
      {"drop_ball_time", ParamKind::Int, 7, "100", &ServerParams::drop_ball_time},
      {"effort_dec", ParamKind::Double, 7, "0.005", &ServerParams::effort_dec},
      {"effort_dec_thr", ParamKind::Double, 7, "0.3", &ServerParams::effort_dec_thr},
      {"effort_inc", ParamKind::Double, 7, "0.01", &ServerParams::effort_inc},
      {"effort_inc_thr", ParamKind::Double, 7, "0.6", &ServerParams::effort_inc_thr},
      {"effort_init", ParamKind::Double, 7, "1", &ServerParams::effort_init},
      {"effort_min", ParamKind::Double, 7, "0.6", &ServerParams::effort_min},
      {"extra_half_time", ParamKind::Int, 13, "100", &ServerParams::extra_half_time},
      {"extra_stamina", ParamKind::Double, 12, "50", &ServerParams::extra_stamina},
      {"fixed_teamname_l", ParamKind::String, 16, "\"\"", &ServerParams::fixed_teamname_l},
      {"fixed_teamname_r", ParamKind::String, 16, "\"\"", &ServerParams::fixed_teamname_r},
      {"focus_dist_noise_rate", ParamKind::Double, 19, "0.0125", &ServerParams::focus_dist_noise_rate},
      {"forbid_kick_off_offside", ParamKind::Bool, 7, "1", &ServerParams::forbid_kick_off_offside},
      {"foul_cycles", ParamKind::Int, 14, "5", &ServerParams::foul_cycles},
      {"foul_detect_probability", ParamKind::Double, 14, "0.5", &ServerParams::foul_detect_probability},
      {"foul_exponent", ParamKind::Double, 14, "10", &ServerParams::foul_exponent},
      {"free_kick_faults", ParamKind::Bool, 8, "1", &ServerParams::free_kick_faults},
      {"freeform_send_period", ParamKind::Int, 8, "20", &ServerParams::freeform_send_period},
      {"freeform_wait_period", ParamKind::Int, 8, "600", &ServerParams::freeform_wait_period},
      {"fullstate_l", ParamKind::Bool, 7, "0", &ServerParams::fullstate_l},
      {"fullstate_r", ParamKind::Bool, 7, "0", &ServerParams::fullstate_r},
      {"game_log_compression", ParamKind::Int, 8, "0", &ServerParams::game_log_compression},
      {"game_log_dated", ParamKind::Bool, 8, "1", &ServerParams::game_log_dated},
      {"game_log_dir", ParamKind::String, 8, "\"./\"", &ServerParams::game_log_dir},
      {"game_log_fixed", ParamKind::Bool, 8, "0", &ServerParams::game_log_fixed},
      {"game_log_fixed_name", ParamKind::String, 8, "\"rcssserver\"", &ServerParams::game_log_fixed_name},
      {"game_log_version", ParamKind::Int, 8, "6", &ServerParams::game_log_version},
      {"game_logging", ParamKind::Bool, 8, "1", &ServerParams::game_logging},
      {"game_over_wait", ParamKind::Int, 9, "100", &ServerParams::game_over_wait},
      {"goal_width", ParamKind::Double, 7, "14.02", &ServerParams::goal_width},
      {"goalie_max_moves", ParamKind::Int, 7, "2", &ServerParams::goalie_max_moves},
      {"golden_goal", ParamKind::Bool, 14, "0", &ServerParams::golden_goal},
      {"half_time", ParamKind::Int, 7, "300", &ServerParams::half_time},
      {"hear_decay", ParamKind::Int, 7, "1", &ServerParams::hear_decay},
      {"hear_inc", ParamKind::Int, 7, "1", &ServerParams::hear_inc},
      {"hear_max", ParamKind::Int, 7, "1", &ServerParams::hear_max},
      {"illegal_defense_dist_x", ParamKind::Double, 16, "16.5", &ServerParams::illegal_defense_dist_x},
      {"illegal_defense_duration", ParamKind::Int, 16, "20", &ServerParams::illegal_defense_duration},
      {"illegal_defense_number", ParamKind::Int, 16, "0", &ServerParams::illegal_defense_number},
      {"illegal_defense_width", ParamKind::Double, 16, "40.32", &ServerParams::illegal_defense_width},
      {"inertia_moment", ParamKind::Double, 7, "5", &ServerParams::inertia_moment},
      {"keepaway", ParamKind::Bool, 9, "0", &ServerParams::keepaway},
      {"keepaway_length", ParamKind::Double, 9, "20", &ServerParams::keepaway_length},
      {"keepaway_log_dated", ParamKind::Bool, 9, "1", &ServerParams::keepaway_log_dated},
      {"keepaway_log_dir", ParamKind::String, 9, "\"./\"", &ServerParams::keepaway_log_dir},
      {"keepaway_log_fixed", ParamKind::Bool, 9, "0", &ServerParams::keepaway_log_fixed},
      {"keepaway_log_fixed_name", ParamKind::String, 9, "\"rcssserver\"", &ServerParams::keepaway_log_fixed_name},
      {"keepaway_logging", ParamKind::Bool, 9, "1", &ServerParams::keepaway_logging},
      {"keepaway_start", ParamKind::Int, 9, "-1", &ServerParams::keepaway_start},
      {"keepaway_width", ParamKind::Double, 9, "20", &ServerParams::keepaway_width},
      {"kick_off_wait", ParamKind::Int, 9, "100", &ServerParams::kick_off_wait},
      {"kick_power_rate", ParamKind::Double, 7, "0.027", &ServerParams::kick_power_rate},
      {"kick_rand", ParamKind::Double, 7, "0.1", &ServerParams::kick_rand},
      {"kick_rand_factor_l", ParamKind::Double, 7, "1", &ServerParams::kick_rand_factor_l},
      {"kick_rand_factor_r", ParamKind::Double, 7, "1", &ServerParams::kick_rand_factor_r},
      {"kickable_margin", ParamKind::Double, 7, "0.7", &ServerParams::kickable_margin},
      {"land_dist_noise_rate", ParamKind::Double, 19, "0.00125", &ServerParams::land_dist_noise_rate},
      {"land_focus_dist_noise_rate", ParamKind::Double, 19, "0.00125", &ServerParams::land_focus_dist_noise_rate},
      {"landmark_file", ParamKind::String, 8, "\"~/.rcssserver-landmark.xml\"", &ServerParams::landmark_file},
      {"log_date_format", ParamKind::String, 8, "\"%Y%m%d%H%M%S-\"", &ServerParams::log_date_format},
      {"log_times", ParamKind::Bool, 8, "0", &ServerParams::log_times},
      {"max_back_tackle_power", ParamKind::Double, 12, "0", &ServerParams::max_back_tackle_power},
      {"max_catch_angle", ParamKind::Double, 17, "90", &ServerParams::max_catch_angle},
      {"max_dash_angle", ParamKind::Double, 13, "180", &ServerParams::max_dash_angle},
      {"max_dash_power", ParamKind::Double, 13, "100", &ServerParams::max_dash_power},
      {"max_goal_kicks", ParamKind::Int, 8, "3", &ServerParams::max_goal_kicks},
      {"max_tackle_power", ParamKind::Double, 12, "100", &ServerParams::max_tackle_power},
      {"maxmoment", ParamKind::Double, 7, "180", &ServerParams::maxmoment},
      {"maxneckang", ParamKind::Double, 7, "90", &ServerParams::maxneckang},
      {"maxneckmoment", ParamKind::Double, 7, "180", &ServerParams::maxneckmoment},
      {"maxpower", ParamKind::Double, 7, "100", &ServerParams::maxpower},
      {"min_catch_angle", ParamKind::Double, 17, "-90", &ServerParams::min_catch_angle},
      {"min_dash_angle", ParamKind::Double, 13, "-180", &ServerParams::min_dash_angle},
      {"min_dash_power", ParamKind::Double, 13, "0", &ServerParams::min_dash_power},
      {"minmoment", ParamKind::Double, 7, "-180", &ServerParams::minmoment},
      {"minneckang", ParamKind::Double, 7, "-90", &ServerParams::minneckang},
      {"minneckmoment", ParamKind::Double, 7, "-180", &ServerParams::minneckmoment},
      {"minpower", ParamKind::Double, 7, "-100", &ServerParams::minpower},
      {"nr_extra_halfs", ParamKind::Int, 9, "2", &ServerParams::nr_extra_halfs},
      {"nr_normal_halfs", ParamKind::Int, 9, "2", &ServerParams::nr_normal_halfs},
      {"offside_active_area_size", ParamKind::Double, 7, "2.5", &ServerParams::offside_active_area_size},
      {"offside_kick_margin", ParamKind::Double, 7, "9.15", &ServerParams::offside_kick_margin},
      {"olcoach_port", ParamKind::Int, 8, "6002", &ServerParams::olcoach_port},
      {"old_coach_hear", ParamKind::Bool, 7, "0", &ServerParams::old_coach_hear},
      {"pen_allow_mult_kicks", ParamKind::Bool, 9, "1", &ServerParams::pen_allow_mult_kicks},
      {"pen_before_setup_wait", ParamKind::Int, 9, "10", &ServerParams::pen_before_setup_wait},
      {"pen_coach_moves_players", ParamKind::Bool, 9, "1", &ServerParams::pen_coach_moves_players},
      {"pen_dist_x", ParamKind::Double, 9, "42.5", &ServerParams::pen_dist_x},
      {"pen_max_extra_kicks", ParamKind::Int, 9, "5", &ServerParams::pen_max_extra_kicks},
      {"pen_max_goalie_dist_x", ParamKind::Double, 9, "14", &ServerParams::pen_max_goalie_dist_x},
      {"pen_nr_kicks", ParamKind::Int, 9, "5", &ServerParams::pen_nr_kicks},
      {"pen_random_winner", ParamKind::Bool, 9, "0", &ServerParams::pen_random_winner},
      {"pen_ready_wait", ParamKind::Int, 9, "10", &ServerParams::pen_ready_wait},
      {"pen_setup_wait", ParamKind::Int, 9, "70", &ServerParams::pen_setup_wait},
      {"pen_taken_wait", ParamKind::Int, 9, "150", &ServerParams::pen_taken_wait},
      {"penalty_shoot_outs", ParamKind::Bool, 9, "1", &ServerParams::penalty_shoot_outs},
      {"player_accel_max", ParamKind::Double, 7, "1", &ServerParams::player_accel_max},
      {"player_decay", ParamKind::Double, 7, "0.4", &ServerParams::player_decay},
      {"player_rand", ParamKind::Double, 7, "0.1", &ServerParams::player_rand},
      {"player_size", ParamKind::Double, 7, "0.3", &ServerParams::player_size},
      {"player_speed_max", ParamKind::Double, 7, "1.05", &ServerParams::player_speed_max},
      {"player_speed_max_min", ParamKind::Double, 12, "0.75", &ServerParams::player_speed_max_min},
      {"player_weight", ParamKind::Double, 7, "60", &ServerParams::player_weight},
      {"point_to_ban", ParamKind::Int, 8, "5", &ServerParams::point_to_ban},
      {"point_to_duration", ParamKind::Int, 8, "20", &ServerParams::point_to_duration},
      {"port", ParamKind::Int, 8, "6000", &ServerParams::port},
      {"prand_factor_l", ParamKind::Double, 7, "1", &ServerParams::prand_factor_l},
      {"prand_factor_r", ParamKind::Double, 7, "1", &ServerParams::prand_factor_r},
      {"profile", ParamKind::Bool, 8, "0", &ServerParams::profile},
      {"proper_goal_kicks", ParamKind::Bool, 8, "0", &ServerParams::proper_goal_kicks},
      {"quantize_step", ParamKind::Double, 7, "0.1", &ServerParams::quantize_step},
      {"quantize_step_l", ParamKind::Double, 7, "0.01", &ServerParams::quantize_step_l},
      {"record_messages", ParamKind::Bool, 8, "0", &ServerParams::record_messages},
      {"recover_dec", ParamKind::Double, 7, "0.002", &ServerParams::recover_dec},
      {"recover_dec_thr", ParamKind::Double, 7, "0.3", &ServerParams::recover_dec_thr},
      {"recover_init", ParamKind::Double, 9, "1", &ServerParams::recover_init},
      {"recover_min", ParamKind::Double, 7, "0.5", &ServerParams::recover_min},
      {"recv_step", ParamKind::Int, 7, "10", &ServerParams::recv_step},
      {"red_card_probability", ParamKind::Double, 15, "0", &ServerParams::red_card_probability},
      {"say_coach_cnt_max", ParamKind::Int, 7, "128", &ServerParams::say_coach_cnt_max},
      {"say_coach_msg_size", ParamKind::Int, 7, "128", &ServerParams::say_coach_msg_size},
      {"say_msg_size", ParamKind::Int, 7, "10", &ServerParams::say_msg_size},
      {"send_comms", ParamKind::Bool, 8, "0", &ServerParams::send_comms},
      {"send_step", ParamKind::Int, 7, "150", &ServerParams::send_step},
      {"send_vi_step", ParamKind::Int, 7, "100", &ServerParams::send_vi_step},
      {"sense_body_step", ParamKind::Int, 7, "100", &ServerParams::sense_body_step},
      {"side_dash_rate", ParamKind::Double, 13, "0.4", &ServerParams::side_dash_rate},
      {"simulator_step", ParamKind::Int, 7, "100", &ServerParams::simulator_step},
      {"slow_down_factor", ParamKind::Int, 7, "1", &ServerParams::slow_down_factor},
      {"slowness_on_top_for_left_team", ParamKind::Double, 8, "1", &ServerParams::slowness_on_top_for_left_team},
      {"slowness_on_top_for_right_team", ParamKind::Double, 8, "1", &ServerParams::slowness_on_top_for_right_team},
      {"stamina_capacity", ParamKind::Double, 13, "130600", &ServerParams::stamina_capacity},
      {"stamina_inc_max", ParamKind::Double, 7, "45", &ServerParams::stamina_inc_max},
      {"stamina_max", ParamKind::Double, 7, "8000", &ServerParams::stamina_max},
      {"start_goal_l", ParamKind::Int, 7, "0", &ServerParams::start_goal_l},
      {"start_goal_r", ParamKind::Int, 7, "0", &ServerParams::start_goal_r},
      {"stopped_ball_vel", ParamKind::Double, 8, "0.01", &ServerParams::stopped_ball_vel},
      {"synch_micro_sleep", ParamKind::Int, 8, "1", &ServerParams::synch_micro_sleep},
      {"synch_mode", ParamKind::Bool, 8, "0", &ServerParams::synch_mode},
      {"synch_offset", ParamKind::Int, 8, "60", &ServerParams::synch_offset},
      {"synch_see_offset", ParamKind::Int, 12, "0", &ServerParams::synch_see_offset},
      {"tackle_back_dist", ParamKind::Double, 8, "0", &ServerParams::tackle_back_dist},
      {"tackle_cycles", ParamKind::Int, 8, "10", &ServerParams::tackle_cycles},
      {"tackle_dist", ParamKind::Double, 8, "2", &ServerParams::tackle_dist},
      {"tackle_exponent", ParamKind::Double, 8, "6", &ServerParams::tackle_exponent},
      {"tackle_power_rate", ParamKind::Double, 8, "0.027", &ServerParams::tackle_power_rate},
      {"tackle_rand_factor", ParamKind::Double, 14, "2", &ServerParams::tackle_rand_factor},
      {"tackle_width", ParamKind::Double, 8, "1.25", &ServerParams::tackle_width},
      {"team_actuator_noise", ParamKind::Bool, 7, "0", &ServerParams::team_actuator_noise},
      {"team_l_start", ParamKind::String, 9, "\"\"", &ServerParams::team_l_start},
      {"team_r_start", ParamKind::String, 9, "\"\"", &ServerParams::team_r_start},
      {"text_log_compression", ParamKind::Int, 8, "0", &ServerParams::text_log_compression},
      {"text_log_dated", ParamKind::Bool, 8, "1", &ServerParams::text_log_dated},
      {"text_log_dir", ParamKind::String, 8, "\"./\"", &ServerParams::text_log_dir},
      {"text_log_fixed", ParamKind::Bool, 8, "0", &ServerParams::text_log_fixed},
      {"text_log_fixed_name", ParamKind::String, 8, "\"rcssserver\"", &ServerParams::text_log_fixed_name},
      {"text_logging", ParamKind::Bool, 8, "1", &ServerParams::text_logging},
      {"use_offside", ParamKind::Bool, 7, "1", &ServerParams::use_offside},
      {"verbose", ParamKind::Bool, 8, "0", &ServerParams::verbose},
      {"visible_angle", ParamKind::Double, 7, "90", &ServerParams::visible_angle},
      {"visible_distance", ParamKind::Double, 7, "3", &ServerParams::visible_distance},
      {"wind_ang", ParamKind::Double, 7, "0", &ServerParams::wind_ang},
      {"wind_dir", ParamKind::Double, 7, "0", &ServerParams::wind_dir},
      {"wind_force", ParamKind::Double, 7, "0", &ServerParams::wind_force},
      {"wind_none", ParamKind::Bool, 7, "0", &ServerParams::wind_none},
      {"wind_rand", ParamKind::Double, 7, "0", &ServerParams::wind_rand},
      {"wind_random", ParamKind::Bool, 7, "0", &ServerParams::wind_random},
  }};
  return table;
}

const std::array<ParamEntry<PlayerParams>, 29>& player_param_table() {
  static const std::array<ParamEntry<PlayerParams>, 29> table{{
      {"allow_mult_default_type", ParamKind::Bool, 12, "0", &PlayerParams::allow_mult_default_type},
      {"catchable_area_l_stretch_max", ParamKind::Double, 14, "1.3", &PlayerParams::catchable_area_l_stretch_max},
      {"catchable_area_l_stretch_min", ParamKind::Double, 14, "1", &PlayerParams::catchable_area_l_stretch_min},
      {"dash_power_rate_delta_max", ParamKind::Double, 7, "0", &PlayerParams::dash_power_rate_delta_max},
      {"dash_power_rate_delta_min", ParamKind::Double, 7, "0", &PlayerParams::dash_power_rate_delta_min},
      {"effort_max_delta_factor", ParamKind::Double, 7, "-0.004", &PlayerParams::effort_max_delta_factor},
      {"effort_min_delta_factor", ParamKind::Double, 7, "-0.004", &PlayerParams::effort_min_delta_factor},
      {"extra_stamina_delta_max", ParamKind::Double, 7, "50", &PlayerParams::extra_stamina_delta_max},
      {"extra_stamina_delta_min", ParamKind::Double, 7, "0", &PlayerParams::extra_stamina_delta_min},
      {"foul_detect_probability_delta_factor", ParamKind::Double, 14, "0", &PlayerParams::foul_detect_probability_delta_factor},
      {"inertia_moment_delta_factor", ParamKind::Double, 7, "25", &PlayerParams::inertia_moment_delta_factor},
      {"kick_power_rate_delta_max", ParamKind::Double, 14, "0", &PlayerParams::kick_power_rate_delta_max},
      {"kick_power_rate_delta_min", ParamKind::Double, 14, "0", &PlayerParams::kick_power_rate_delta_min},
      {"kick_rand_delta_factor", ParamKind::Double, 7, "1", &PlayerParams::kick_rand_delta_factor},
      {"kickable_margin_delta_max", ParamKind::Double, 7, "0.1", &PlayerParams::kickable_margin_delta_max},
      {"kickable_margin_delta_min", ParamKind::Double, 7, "-0.1", &PlayerParams::kickable_margin_delta_min},
      {"new_dash_power_rate_delta_max", ParamKind::Double, 8, "0.0008", &PlayerParams::new_dash_power_rate_delta_max},
      {"new_dash_power_rate_delta_min", ParamKind::Double, 8, "-0.0012", &PlayerParams::new_dash_power_rate_delta_min},
      {"new_stamina_inc_max_delta_factor", ParamKind::Double, 8, "-6000", &PlayerParams::new_stamina_inc_max_delta_factor},
      {"player_decay_delta_max", ParamKind::Double, 7, "0.1", &PlayerParams::player_decay_delta_max},
      {"player_decay_delta_min", ParamKind::Double, 7, "-0.1", &PlayerParams::player_decay_delta_min},
      {"player_size_delta_factor", ParamKind::Double, 7, "-100", &PlayerParams::player_size_delta_factor},
      {"player_speed_max_delta_max", ParamKind::Double, 7, "0", &PlayerParams::player_speed_max_delta_max},
      {"player_speed_max_delta_min", ParamKind::Double, 7, "0", &PlayerParams::player_speed_max_delta_min},
      {"player_types", ParamKind::Int, 7, "18", &PlayerParams::player_types},
      {"pt_max", ParamKind::Int, 7, "1", &PlayerParams::pt_max},
      {"random_seed", ParamKind::Int, 8, "-1", &PlayerParams::random_seed},
      {"stamina_inc_max_delta_factor", ParamKind::Double, 7, "0", &PlayerParams::stamina_inc_max_delta_factor},
      {"subs_max", ParamKind::Int, 7, "3", &PlayerParams::subs_max},
  }};
  return table;
}

namespace {

bool parse_double(std::string_view s, double& out) {
  if (s.empty()) return false;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && ptr == s.data() + s.size();
}

bool parse_bool(std::string_view s, bool& out) {
  if (s == "1" || s == "true" || s == "on") { out = true; return true; }
  if (s == "0" || s == "false" || s == "off") { out = false; return true; }
  return false;
}

std::string_view unquote(std::string_view s) {
  if (s.size() >= 2 && s.front() == '"' && s.back() == '"') return s.substr(1, s.size() - 2);
  return s;
}

template <class Struct, std::size_t N>
ParamSetResult set_from_table(const std::array<ParamEntry<Struct>, N>& table, Struct& p,
                              std::string_view name, std::string_view value) {
  // The tables are sorted by name, as the server sends them.
  const auto it = std::lower_bound(table.begin(), table.end(), name,
                                   [](const ParamEntry<Struct>& e, std::string_view n) { return e.name < n; });
  if (it == table.end() || it->name != name) return ParamSetResult::UnknownName;
  return std::visit(
      [&](auto member) -> ParamSetResult {
        using T = std::remove_reference_t<decltype(p.*member)>;
        if constexpr (std::is_same_v<T, double>) {
          double v;
          if (!parse_double(value, v)) return ParamSetResult::BadValue;
          p.*member = v;
        } else if constexpr (std::is_same_v<T, int>) {
          double v;  // the server prints ints as ints, but accept "3.0" from hand-written options
          if (!parse_double(value, v) || v != std::floor(v)) return ParamSetResult::BadValue;
          p.*member = static_cast<int>(v);
        } else if constexpr (std::is_same_v<T, bool>) {
          bool v;
          if (!parse_bool(value, v)) return ParamSetResult::BadValue;
          p.*member = v;
        } else {
          p.*member = std::string(unquote(value));
        }
        return ParamSetResult::Ok;
      },
      it->member);
}

}  // namespace

ParamSetResult set_param(ServerParams& p, std::string_view name, std::string_view value) {
  return set_from_table(server_param_table(), p, name, value);
}

ParamSetResult set_param(PlayerParams& p, std::string_view name, std::string_view value) {
  return set_from_table(player_param_table(), p, name, value);
}

ParamSetResult set_param(PlayerType& t, std::string_view name, std::string_view value) {
  if (name == "id") {
    double v;
    if (!parse_double(value, v) || v != std::floor(v) || v < 0) return ParamSetResult::BadValue;
    t.id = static_cast<int>(v);
    return ParamSetResult::Ok;
  }
  struct Field { std::string_view name; double PlayerType::*member; };
  static constexpr Field fields[] = {
      {"player_speed_max", &PlayerType::player_speed_max}, {"stamina_inc_max", &PlayerType::stamina_inc_max},
      {"player_decay", &PlayerType::player_decay}, {"inertia_moment", &PlayerType::inertia_moment},
      {"dash_power_rate", &PlayerType::dash_power_rate}, {"player_size", &PlayerType::player_size},
      {"kickable_margin", &PlayerType::kickable_margin}, {"kick_rand", &PlayerType::kick_rand},
      {"extra_stamina", &PlayerType::extra_stamina}, {"effort_max", &PlayerType::effort_max},
      {"effort_min", &PlayerType::effort_min}, {"kick_power_rate", &PlayerType::kick_power_rate},
      {"foul_detect_probability", &PlayerType::foul_detect_probability},
      {"catchable_area_l_stretch", &PlayerType::catchable_area_l_stretch},
      {"unum_far_length", &PlayerType::unum_far_length}, {"unum_too_far_length", &PlayerType::unum_too_far_length},
      {"team_far_length", &PlayerType::team_far_length}, {"team_too_far_length", &PlayerType::team_too_far_length},
      {"player_max_observation_length", &PlayerType::player_max_observation_length},
      {"ball_vel_far_length", &PlayerType::ball_vel_far_length},
      {"ball_vel_too_far_length", &PlayerType::ball_vel_too_far_length},
      {"ball_max_observation_length", &PlayerType::ball_max_observation_length},
      {"flag_chg_far_length", &PlayerType::flag_chg_far_length},
      {"flag_chg_too_far_length", &PlayerType::flag_chg_too_far_length},
      {"flag_max_observation_length", &PlayerType::flag_max_observation_length},
      {"dist_noise_rate", &PlayerType::dist_noise_rate}, {"focus_dist_noise_rate", &PlayerType::focus_dist_noise_rate},
      {"land_dist_noise_rate", &PlayerType::land_dist_noise_rate},
      {"land_focus_dist_noise_rate", &PlayerType::land_focus_dist_noise_rate},
  };
  for (const Field& f : fields) {
    if (f.name == name) {
      double v;
      if (!parse_double(value, v)) return ParamSetResult::BadValue;
      t.*(f.member) = v;
      return ParamSetResult::Ok;
    }
  }
  return ParamSetResult::UnknownName;
}

std::string format_param_value(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);  // %g == iostream default precision 6
  return buf;
}

}  // namespace fullback
