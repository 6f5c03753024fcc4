#pragma once
// Writes the self-contained replay page: the HTML/JS template (src/replay_template.html,
// embedded at build time) with the metadata as JSON and the encoded frames (and beliefs) as
// base64 blocks. No network, no external scripts: it opens from file://.
#include <iosfwd>
#include <string>
#include <string_view>

#include <fullback/replay/belief_log.h>
#include <fullback/replay/frame_log.h>

namespace fullback::replay {

/// The page template as embedded at build time.
std::string_view replay_template();

struct PageOptions {
  std::string title;        ///< shown in the page; default: the teams and the score
  std::string source_name;  ///< the log's file name, for the page
};

/// Where a log stopped, in words (empty for a complete log): for the page and the console.
std::string stop_note(const FrameLog& log);

/// The page for a log (that loaded ok) and optional beliefs.
void write_replay_page(std::ostream& out, const FrameLog& log, const BeliefSet* beliefs, const PageOptions& options);

}  // namespace fullback::replay
