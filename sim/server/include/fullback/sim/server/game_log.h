#pragma once
// rcssserver text game log, version 6 ("ULG6", or 5 with server::game_log_version=5):
// parameter headers, then (playmode ...),
// (team ...) and (msg ...) lines when they change and one (show ...) line per step, so
// rcssmonitor / soccerwindow2 can replay the match.
#include <cstdio>
#include <string>
#include <string_view>

#include <fullback/sdk/world_state.h>
#include <fullback/sim/match_state.h>
#include <fullback/sim/server/text_buffer.h>

namespace fullback::sim::server {

/// Per-player values the log needs that the core does not keep.
struct LogPlayerExtras {
  Side attention_side = Side::Neutral;
  int attention_unum = 0;
  int attention_count = 0;
};

class GameLog {
 public:
  GameLog() = default;
  GameLog(const GameLog&) = delete;
  GameLog& operator=(const GameLog&) = delete;
  ~GameLog();

  /// Opens `path` and writes the header and parameter lines. false (and `error`) on failure.
  bool open(const std::string& path, const GameParams& gp, int seed_used, std::string& error);
  bool is_open() const { return file_ != nullptr; }
  void close();

  /// Writes playmode/team lines if they changed, then the show line of this step.
  void write_step(const MatchState& st, const GameParams& gp, std::string_view left, std::string_view right,
                  const LogPlayerExtras* extras);
  void write_msg(int time, int board, std::string_view text);

  /// One show line (without newline), exposed for tests.
  /// version 6 adds (fp dist dir) and the change_focus count.
  static void format_show(TextBuffer& out, const MatchState& st, const GameParams& gp, const LogPlayerExtras* extras,
                          int version);

 private:
  void put_line(const TextBuffer& b);

  std::FILE* file_ = nullptr;
  int version_ = 6;
  TextBuffer buf_;
  int last_mode_ = -1;
  int last_score_l_ = -1, last_score_r_ = -1;
  std::string last_left_, last_right_;
};

}  // namespace fullback::sim::server
