#pragma once
// Server, player and player-type parameters as rcssserver 19 sends them, with its defaults.
// A world model starts from these defaults and overwrites them from the server's messages.
// Each set is written once, as a list in params/*.def (type, name, default, since); the members
// below are made from those lists, and so are the wire tables that read and write the messages
// (core/param_wire, not part of the SDK).
#include <string>

#include <fullback/sdk/export.h>

namespace fullback {

#define FULLBACK_PARAM(type, name, default_value, since) type name = default_value;

/// Every parameter of rcssserver 19's (server_param ...) message, with the server defaults.
struct FULLBACK_SDK_API ServerParams {
#include <fullback/sdk/params/server.def>
};

/// Every parameter of the (player_param ...) message, with the server defaults.
struct FULLBACK_SDK_API PlayerParams {
#include <fullback/sdk/params/player.def>
};

/// One heterogeneous player type, fields in the order of the (player_type ...) message
/// (defaults: type 0).
struct FULLBACK_SDK_API PlayerType {
#include <fullback/sdk/params/player_type.def>

  /// Kickable distance: player_size + ball_size + kickable_margin (1.085 for type 0).
  double kickable_area(double ball_size = 0.085) const { return player_size + ball_size + kickable_margin; }
  /// Terminal speed reachable by dashing at full power with effort_max.
  double real_speed_max(double max_dash_power = 100.0, double player_accel_max = 1.0) const {
    double accel = max_dash_power * dash_power_rate * effort_max;
    if (accel > player_accel_max) accel = player_accel_max;
    const double v = accel / (1.0 - player_decay);
    return v > player_speed_max ? player_speed_max : v;
  }
};

#undef FULLBACK_PARAM

/// Number of player types rcssserver 19 sends (player_param player_types).
inline constexpr int kMaxPlayerTypes = 18;

}  // namespace fullback
