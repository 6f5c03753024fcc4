#pragma once
// Makes a decision's CommandSet legal before it is encoded: at most one body command (plus a
// v18+/v19 bipedal dash after a kick or catch), arguments clipped to the server's ranges,
// commands the server would refuse or ignore dropped. Keeps (error ...) replies and lost-command
// false alarms away; each change is counted so the loop can log it.
#include <fullback/protocol/encoder.h>
#include <fullback/sdk/commands.h>
#include <fullback/sdk/params.h>
#include <fullback/sdk/types.h>

namespace fullback::agent {

struct LegalityContext {
  double protocol_version = 19;
  bool goalie = false;
  int self_unum = 0;
  bool frozen = false;        ///< tackle or foul freeze running: body commands are not executed
  int arm_movable = 0;        ///< > 0: a pointto is refused this cycle
  protocol::CommandLimits limits;
};

struct LegalityReport {
  int clipped = 0;            ///< arguments moved into range
  int dropped = 0;            ///< commands removed
  bool changed() const { return clipped + dropped > 0; }
};

/// Command range limits from the server parameters.
protocol::CommandLimits limits_from(const ServerParams& sp);

/// True when `text` can be said: 1..say_msg_size characters from the server's say alphabet.
bool sayable(std::string_view text, int say_msg_size);

LegalityReport legalize(CommandSet& cmds, const LegalityContext& ctx);

}  // namespace fullback::agent
