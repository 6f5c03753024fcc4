#pragma once
// The replays of a match series (fullback-match): one page next to each match's game log, and
// the links to them (and to each goal's cycle, page.html#t=CYCLE) for summary.md.
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

namespace fullback::replay {

struct MatchReplay {
  int index = 0;
  std::filesystem::path page;  ///< written page; empty when it could not be written
  std::string error;           ///< why not (the log's error, naming the file)
  std::string note;            ///< where a cut-off log stops, empty when complete
  struct Goal {
    int cycle = 0;
    char side = 'l';
  };
  std::vector<Goal> goals;
};

/// Reads `rcg` and writes its replay page to `page` (no beliefs).
MatchReplay write_match_replay(int index, const std::filesystem::path& rcg, const std::filesystem::path& page);

/// A Markdown section linking each replay and its goals, with paths relative to `base` (the
/// directory summary.md is in).
void write_replay_links(std::ostream& md, const std::vector<MatchReplay>& replays, const std::filesystem::path& base);

}  // namespace fullback::replay
