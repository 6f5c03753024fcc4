#pragma once
// The (server_param ...), (player_param ...) and (player_type ...) messages' entries as tables:
// the wire name, the protocol version from which the server sends it, and the member of the
// SDK's ServerParams / PlayerParams / PlayerType it sets. Made from the SDK's parameter lists
// (fullback/sdk/params/*.def), so a parameter is written once.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <variant>

#include <fullback/sdk/params.h>

namespace fullback::param_wire {

/// One entry of a parameter message.
template <class Struct>
struct ParamEntry {
  std::string_view name;
  int since;  ///< the protocol version from which the server sends it (0: every version)
  std::variant<double Struct::*, int Struct::*, bool Struct::*, std::string Struct::*> member;
};

/// The 200 server parameters in the order rcssserver sends them (alphabetical).
std::span<const ParamEntry<ServerParams>> server_param_table();
/// The 29 player parameters in the order rcssserver sends them (alphabetical).
std::span<const ParamEntry<PlayerParams>> player_param_table();
/// The player type's fields in message order, "id" first.
std::span<const ParamEntry<PlayerType>> player_type_table();

enum class ParamSetResult : std::uint8_t { Ok, UnknownName, BadValue };

/// Sets one parameter from its wire text (numbers as the server prints them, bools 0/1 or
/// true/false/on/off, strings with or without quotes).
ParamSetResult set_param(ServerParams& p, std::string_view name, std::string_view value);
ParamSetResult set_param(PlayerParams& p, std::string_view name, std::string_view value);
/// Sets a player-type field by its wire name ("id": a whole number >= 0).
ParamSetResult set_param(PlayerType& t, std::string_view name, std::string_view value);

/// Formats a value as rcssserver prints it (iostream default: 6 significant digits).
std::string format_param_value(double v);

}  // namespace fullback::param_wire
