#pragma once
// Counts the commands sent per kind and compares them with the server's counters in
// sense_body, to detect commands the server never executed (lost datagrams, commands that
// arrived after the step). Only kinds the server counts whenever it receives them are checked:
// kick, catch and move are counted only when they take effect, so they cannot be judged.
#include <array>
#include <cstdint>

#include <fullback/protocol/messages.h>
#include <fullback/sdk/commands.h>

namespace fullback::agent {

enum class CommandKind : std::uint8_t { Dash, Turn, Tackle, TurnNeck, ChangeView, ChangeFocus, Say, Count_ };
inline constexpr int kCommandKinds = static_cast<int>(CommandKind::Count_);

struct CommandCounts {
  std::array<int, kCommandKinds> n{};
  int& operator[](CommandKind k) { return n[static_cast<int>(k)]; }
  int operator[](CommandKind k) const { return n[static_cast<int>(k)]; }
};

/// The checked counters of a sense_body message.
CommandCounts counts_of(const protocol::SenseBodyMessage& sb);
/// How many of each checked kind one cycle's command set holds.
CommandCounts counts_of(const CommandSet& cmds);

class CommandTracker {
 public:
  /// strict: every command sent before a sense_body must be counted in it (synch mode, where
  /// the server executes everything sent before (done)). Otherwise a shortfall must last two
  /// sense_bodies, because in real-time mode a command may land just after the step.
  explicit CommandTracker(bool strict = false) : strict_(strict) {}

  void set_strict(bool strict) { strict_ = strict; }
  void on_sent(const CommandSet& cmds);
  /// Returns how many commands were newly found lost; resynchronises on the server's counts.
  int on_sense_body(const CommandCounts& observed);

  int lost() const { return lost_total_; }
  int lost(CommandKind k) const { return lost_[k]; }

 private:
  bool strict_;
  bool synced_ = false;
  CommandCounts sent_;
  CommandCounts deficit_;  ///< sent but not yet counted at the last sense_body
  CommandCounts offset_;   ///< server count minus our count, fixed at sync and on each loss
  CommandCounts lost_;
  int lost_total_ = 0;
};

}  // namespace fullback::agent
