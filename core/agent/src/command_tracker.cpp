#include <fullback/agent/command_tracker.h>

#include <algorithm>
#include <variant>

namespace fullback::agent {

CommandCounts counts_of(const protocol::SenseBodyMessage& sb) {
  CommandCounts c;
  c[CommandKind::Dash] = sb.dash_count;
  c[CommandKind::Turn] = sb.turn_count;
  c[CommandKind::Tackle] = sb.tackle_count;
  c[CommandKind::TurnNeck] = sb.turn_neck_count;
  c[CommandKind::ChangeView] = sb.change_view_count;
  c[CommandKind::ChangeFocus] = sb.change_focus_count;
  c[CommandKind::Say] = sb.say_count;
  return c;
}

CommandCounts counts_of(const CommandSet& cmds) {
  CommandCounts c;
  // The server counts a dash once per step in which any leg dashed.
  if (std::holds_alternative<Dash>(cmds.body) || std::holds_alternative<BipedalDash>(cmds.body) || cmds.leg_dash_after_kick)
    c[CommandKind::Dash] = 1;
  if (std::holds_alternative<Turn>(cmds.body)) c[CommandKind::Turn] = 1;
  if (std::holds_alternative<Tackle>(cmds.body)) c[CommandKind::Tackle] = 1;
  if (cmds.turn_neck) c[CommandKind::TurnNeck] = 1;
  if (cmds.change_view) c[CommandKind::ChangeView] = 1;
  if (cmds.change_focus) c[CommandKind::ChangeFocus] = 1;
  if (cmds.say) c[CommandKind::Say] = 1;
  return c;
}

void CommandTracker::on_sent(const CommandSet& cmds) {
  const CommandCounts c = counts_of(cmds);
  for (int i = 0; i < kCommandKinds; ++i) sent_.n[i] += c.n[i];
}

int CommandTracker::on_sense_body(const CommandCounts& observed) {
  int newly_lost = 0;
  for (int i = 0; i < kCommandKinds; ++i) {
    if (!synced_) {
      offset_.n[i] = observed.n[i] - sent_.n[i];  // e.g. after a reconnect the server's counts are not ours
      deficit_.n[i] = 0;
      continue;
    }
    int deficit = sent_.n[i] + offset_.n[i] - observed.n[i];
    if (deficit < 0) {                            // the server counted more than we sent: follow it
      offset_.n[i] -= deficit;
      deficit = 0;
    }
    // Strict: everything sent before this sense_body must be counted. Otherwise a deficit is
    // only a loss once it outlives one step (a late command counts one step later; if it
    // collides with the next command of its kind, only one of them runs: a real loss).
    const int lost = strict_ ? deficit : std::min(deficit, deficit_.n[i]);
    if (lost > 0) {
      lost_.n[i] += lost;
      newly_lost += lost;
      offset_.n[i] -= lost;
      deficit -= lost;
    }
    deficit_.n[i] = deficit;
  }
  synced_ = true;
  lost_total_ += newly_lost;
  return newly_lost;
}

}  // namespace fullback::agent
