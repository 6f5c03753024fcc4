#pragma once
// Parses a client datagram as recorded in a transcript ("(dash 100)(turn_neck 0)(done)")
// back into a CommandSet, so recorded traffic can drive the world model's dead reckoning.
#include <string_view>

#include <fullback/sdk/commands.h>

namespace fullback::wm_accuracy {

/// Adds the commands of `datagram` to `out`. As the server executes only the first body
/// command of a cycle, an existing body command is kept. Unknown commands are skipped.
/// Returns false when the text is not a sequence of S-expressions.
bool parse_sent_commands(std::string_view datagram, CommandSet& out);

}  // namespace fullback::wm_accuracy
