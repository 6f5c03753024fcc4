// Heterogeneous player types as rcssserver 19 draws them (docs/physics.md §14.1).
#include <algorithm>
#include <cmath>
#include <random>

#include <fullback/sim/field.h>
#include <fullback/sim/simulator.h>

namespace fullback::sim {
namespace {

PlayerType default_type(const ServerParams& sp) {
  PlayerType t;
  t.id = 0;
  t.player_speed_max = sp.player_speed_max;
  t.stamina_inc_max = sp.stamina_inc_max;
  t.player_decay = sp.player_decay;
  t.inertia_moment = sp.inertia_moment;
  t.dash_power_rate = sp.dash_power_rate;
  t.player_size = sp.player_size;
  t.kickable_margin = sp.kickable_margin;
  t.kick_rand = sp.kick_rand;
  t.extra_stamina = sp.extra_stamina;
  t.effort_max = sp.effort_init;
  t.effort_min = sp.effort_min;
  t.kick_power_rate = sp.kick_power_rate;
  t.foul_detect_probability = sp.foul_detect_probability;
  t.catchable_area_l_stretch = 1.0;
  t.dist_noise_rate = sp.dist_noise_rate;
  t.focus_dist_noise_rate = sp.focus_dist_noise_rate;
  t.land_dist_noise_rate = sp.land_dist_noise_rate;
  t.land_focus_dist_noise_rate = sp.land_focus_dist_noise_rate;
  return t;
}

}  // namespace

void generate_player_types(GameParams& params, std::uint64_t fallback_seed) {
  const auto& sp = params.server;
  const auto& pp = params.player;
  const int count = std::clamp(pp.player_types, 1, kMaxPlayerTypes);
  std::mt19937 engine(static_cast<std::mt19937::result_type>(pp.random_seed >= 0 ? pp.random_seed : fallback_seed));
  auto draw = [&](double lo, double hi) {
    if (lo == hi) return lo;
    if (lo > hi) std::swap(lo, hi);
    return std::uniform_real_distribution<double>(lo, hi)(engine);
  };
  const PlayerType base = default_type(sp);
  params.types[0] = base;
  for (int id = 1; id < count; ++id) {
    PlayerType t = base;
    bool ok = false;
    // Like rcssserver, a trial stops drawing at the first value out of range.
    for (int trial = 0; trial < 1000 && !ok; ++trial) {
      t = base;
      t.id = id;
      double d = draw(pp.player_speed_max_delta_min, pp.player_speed_max_delta_max);
      t.player_speed_max = base.player_speed_max + d;
      if (t.player_speed_max <= 0.0) continue;
      t.stamina_inc_max = base.stamina_inc_max + d * pp.stamina_inc_max_delta_factor;
      if (t.stamina_inc_max <= 0.0) continue;
      d = draw(pp.player_decay_delta_min, pp.player_decay_delta_max);
      t.player_decay = base.player_decay + d;
      if (t.player_decay <= 0.0) continue;
      t.inertia_moment = base.inertia_moment + d * pp.inertia_moment_delta_factor;
      if (t.inertia_moment < 0.0) continue;
      d = draw(pp.dash_power_rate_delta_min, pp.dash_power_rate_delta_max);
      t.dash_power_rate = base.dash_power_rate + d;
      if (t.dash_power_rate <= 0.0) continue;
      t.player_size = base.player_size + d * pp.player_size_delta_factor;
      if (t.player_size <= 0.0) continue;
      d = draw(pp.new_dash_power_rate_delta_min, pp.new_dash_power_rate_delta_max);
      t.dash_power_rate = base.dash_power_rate + d;
      if (t.dash_power_rate <= 0.0) continue;
      t.stamina_inc_max = base.stamina_inc_max + d * pp.new_stamina_inc_max_delta_factor;
      if (t.stamina_inc_max <= 0.0) continue;
      d = draw(pp.kickable_margin_delta_min, pp.kickable_margin_delta_max);
      t.kickable_margin = base.kickable_margin + d;
      if (t.kickable_margin <= 0.0) continue;
      t.kick_rand = base.kick_rand + d * pp.kick_rand_delta_factor;
      if (t.kick_rand < 0.0) continue;
      d = draw(pp.extra_stamina_delta_min, pp.extra_stamina_delta_max);
      t.extra_stamina = base.extra_stamina + d;
      if (t.extra_stamina < 0.0) continue;
      t.effort_max = base.effort_max + d * pp.effort_max_delta_factor;
      t.effort_min = base.effort_min + d * pp.effort_min_delta_factor;
      if (t.effort_max <= 0.0 || t.effort_min <= 0.0) continue;
      d = draw(pp.kick_power_rate_delta_min, pp.kick_power_rate_delta_max);
      t.kick_power_rate = base.kick_power_rate + d;
      t.foul_detect_probability = base.foul_detect_probability + d * pp.foul_detect_probability_delta_factor;
      t.catchable_area_l_stretch = draw(pp.catchable_area_l_stretch_min, pp.catchable_area_l_stretch_max);
      const double top = sp.maxpower * t.dash_power_rate * t.effort_max / (1.0 - t.player_decay);
      ok = sp.player_speed_max_min - field::kEps < top && top < t.player_speed_max + field::kEps;
    }
    if (!ok) {
      t = base;
      t.id = id;
    }
    params.types[id] = t;
  }
  params.type_count = count;
}

}  // namespace fullback::sim
