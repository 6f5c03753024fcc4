#pragma once
// Player commands as plain values. A decision writes them into a CommandSet; the runtime
// checks ranges and encodes them (core/protocol) into one datagram per cycle.
#include <array>
#include <cstdint>
#include <optional>
#include <string_view>
#include <variant>

#include <fullback/sdk/types.h>

namespace fullback {

// ---- body ("main") commands: one per cycle -------------------------------------------
struct Dash { double power = 0; double dir = 0; };          ///< (dash P D); dir relative to body
struct LegCommand { double power = 0; double dir = 0; };
struct BipedalDash {                                          ///< v19 (dash (l P D) (r P D))
  std::optional<LegCommand> left, right;
};
struct Turn { double moment = 0; };                           ///< degrees, before inertia
struct Kick { double power = 0; double dir = 0; };            ///< dir relative to body
struct Tackle { double dir = 0; std::optional<bool> foul; };  ///< (tackle D [on|off])
struct Catch { double dir = 0; };                             ///< goalie only, relative to body
struct Move { double x = 0; double y = 0; };                  ///< own-team frame

using BodyCommand = std::variant<std::monostate, Dash, BipedalDash, Turn, Kick, Tackle, Catch, Move>;

// ---- other commands ------------------------------------------------------------------
struct TurnNeck { double moment = 0; };
struct ChangeView { ViewWidth width = ViewWidth::Normal; std::optional<ViewQuality> quality; };
struct ChangeFocus { double ddist = 0; double ddir = 0; };

/// Fixed-capacity text, so composing a command allocates nothing.
template <std::size_t N>
struct FixedText {
  std::array<char, N> data{};
  std::uint16_t size = 0;
  constexpr FixedText() = default;
  /// Truncates to N characters.
  FixedText(std::string_view s) { assign(s); }
  void assign(std::string_view s) {
    size = static_cast<std::uint16_t>(s.size() < N ? s.size() : N);
    for (std::size_t i = 0; i < size; ++i) data[i] = s[i];
  }
  std::string_view view() const { return {data.data(), size}; }
  bool empty() const { return size == 0; }
};

struct Say { FixedText<128> message; };                      ///< players: <= say_msg_size (10)
struct PointTo { double dist = 0; double dir = 0; };          ///< dir relative to head
struct PointToOff {};
struct AttentionTo { bool our_team = true; int unum = 0; };
struct AttentionToOff {};
using ArmCommand = std::variant<std::monostate, PointTo, PointToOff>;
using AttentionCommand = std::variant<std::monostate, AttentionTo, AttentionToOff>;

/// Everything one player sends in one cycle. At most one body command, except that a v19
/// bipedal dash may follow a kick or catch in the same cycle (the server checks leg marks
/// only for those, docs/protocol.md §7.1).
struct CommandSet {
  BodyCommand body;
  std::optional<BipedalDash> leg_dash_after_kick;
  std::optional<TurnNeck> turn_neck;
  std::optional<ChangeView> change_view;
  std::optional<ChangeFocus> change_focus;
  std::optional<Say> say;
  ArmCommand arm;
  AttentionCommand attention;

  bool has_body() const { return !std::holds_alternative<std::monostate>(body); }
  void clear() { *this = CommandSet{}; }
};

}  // namespace fullback
