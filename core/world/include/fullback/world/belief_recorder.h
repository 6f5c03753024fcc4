#pragma once
// Records what a player believes each cycle (its noisy world model) so the replay can draw it
// over the truth of the game log. One text file per player, in the server's global frame
// (the log's frame, not the own-team frame), positions in metres with two decimals:
//
//   fullback-belief 1 <l|r> <unum> <team>
//   <time> <self x> <self y> <body> <neck> <view deg> <self count> <ball x> <ball y> <ball count>
//          <receiver> <n> { <l|r|n><unum> <x> <y> <count> } x n
//
// body is global, neck relative to body (degrees, as in the log); view deg is the visible
// angle of the view width; counts are the WM's PosCounts (1000: never seen); receiver is the
// uniform number a predictor named this cycle, 0 for none; unum 0 is a player the WM has not
// identified. The format is described in docs/replay.md.
//
// Recording must not cost the player its cycle: each record is formatted with to_chars into a
// buffer allocated once, which is written out only when it is nearly full (or at close).
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <fullback/sdk/world_state.h>

namespace fullback::world {

class BeliefRecorder {
 public:
  static constexpr std::size_t kBufferBytes = 1 << 18;
  static constexpr std::size_t kMaxRecordBytes = 160 + 32 * kMaxPlayers;  // generous: 27 bytes a player

  BeliefRecorder() = default;
  ~BeliefRecorder() { close(); }
  BeliefRecorder(const BeliefRecorder&) = delete;
  BeliefRecorder& operator=(const BeliefRecorder&) = delete;

  /// Opens (truncates) `path` and writes the header. Returns an error naming the file, or "".
  std::string open(const std::string& path, Side side, int unum, std::string_view team);
  bool is_open() const { return file_ != nullptr; }

  /// Appends one record of `wm` (own-team frame, converted to global). `receiver`: the unum the
  /// predictor named this cycle, 0 for none. Writes to disk only when the buffer is full.
  void record(const WorldState& wm, int receiver = 0);
  /// Formats one record into `out` (at least kMaxRecordBytes), returns the bytes written.
  static std::size_t format_record(const WorldState& wm, int receiver, char* out);

  void flush();
  void close();
  long records() const { return records_; }
  long flushes() const { return flushes_; }

 private:
  std::FILE* file_ = nullptr;
  std::vector<char> buf_;
  std::size_t used_ = 0;
  long records_ = 0;
  long flushes_ = 0;
};

}  // namespace fullback::world
