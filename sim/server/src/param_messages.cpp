#include <fullback/sim/server/param_messages.h>

namespace fullback::sim::server {
namespace {

template <class Struct>
void write_value(TextBuffer& out, const Struct& s, const ParamEntry<Struct>& e) {
  std::visit([&](auto member) {
    using M = std::remove_cvref_t<decltype(s.*member)>;
    if constexpr (std::is_same_v<M, double>) out.put_num(s.*member);
    else if constexpr (std::is_same_v<M, int>) out.put_int(s.*member);
    else if constexpr (std::is_same_v<M, bool>) out.put_int((s.*member) ? 1 : 0);
    else out.put('"').put(s.*member).put('"');
  }, e.member);
}

}  // namespace

void write_server_param(TextBuffer& out, const ServerParams& p, int version) {
  out.put("(server_param ");
  for (const auto& e : server_param_table()) {
    if (e.since > version) continue;
    out.put('(').put(e.name).put(' ');
    write_value(out, p, e);
    out.put(')');
  }
  out.put(')');
}

void write_player_param(TextBuffer& out, const PlayerParams& p, int seed_used) {
  out.put("(player_param ");
  for (const auto& e : player_param_table()) {
    out.put('(').put(e.name).put(' ');
    if (e.name == "random_seed") out.put_int(seed_used);
    else write_value(out, p, e);
    out.put(')');
  }
  out.put(')');
}

void write_player_type(TextBuffer& out, const PlayerType& t, int version) {
  auto f = [&out](std::string_view name, double v) { out.put('(').put(name).put(' ').put_num(v).put(')'); };
  out.put("(player_type (id ").put_int(t.id).put(')');
  f("player_speed_max", t.player_speed_max);
  f("stamina_inc_max", t.stamina_inc_max);
  f("player_decay", t.player_decay);
  f("inertia_moment", t.inertia_moment);
  f("dash_power_rate", t.dash_power_rate);
  f("player_size", t.player_size);
  f("kickable_margin", t.kickable_margin);
  f("kick_rand", t.kick_rand);
  f("extra_stamina", t.extra_stamina);
  f("effort_max", t.effort_max);
  f("effort_min", t.effort_min);
  f("kick_power_rate", t.kick_power_rate);
  f("foul_detect_probability", t.foul_detect_probability);
  f("catchable_area_l_stretch", t.catchable_area_l_stretch);
  f("unum_far_length", t.unum_far_length);
  f("unum_too_far_length", t.unum_too_far_length);
  f("team_far_length", t.team_far_length);
  f("team_too_far_length", t.team_too_far_length);
  f("player_max_observation_length", t.player_max_observation_length);
  f("ball_vel_far_length", t.ball_vel_far_length);
  f("ball_vel_too_far_length", t.ball_vel_too_far_length);
  f("ball_max_observation_length", t.ball_max_observation_length);
  f("flag_chg_far_length", t.flag_chg_far_length);
  f("flag_chg_too_far_length", t.flag_chg_too_far_length);
  f("flag_max_observation_length", t.flag_max_observation_length);
  if (version >= 19) {
    f("dist_noise_rate", t.dist_noise_rate);
    f("focus_dist_noise_rate", t.focus_dist_noise_rate);
    f("land_dist_noise_rate", t.land_dist_noise_rate);
    f("land_focus_dist_noise_rate", t.land_focus_dist_noise_rate);
  }
  out.put(')');
}

}  // namespace fullback::sim::server
