#pragma once
// Using the skills from a behaviour: plugins decide on a WorldView and write into Actions, the
// skills read a WorldState and write a CommandSet. Run a skill into a local CommandSet on
// world.state(), then forward its body command:
//
//   CommandSet tmp;
//   skills::smart_kick(world.state(), target, 2.5, tmp);
//   skills::forward_body(tmp, act);
#include <fullback/sdk/actions.h>
#include <fullback/sdk/commands.h>
#include <fullback/sdk/export.h>

namespace fullback::skills {

/// Forwards cmd's body command (dash, turn, kick, tackle, catch, move) through act. False when
/// cmd has none, act already has a body command, or the command has no Actions equivalent
/// (bipedal dashes; CommandSet::leg_dash_after_kick is not forwarded either).
FULLBACK_SDK_API bool forward_body(const CommandSet& cmd, Actions& act);

}  // namespace fullback::skills
