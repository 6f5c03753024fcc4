#pragma once
// A streaming reader for rcssserver's text game log (.rcg, ULG version 5 and 6), as written by
// rcssserver 19 and fullback-sim. It reads the file line by line through one fixed buffer and
// hands each understood line to an RcgHandler: the few server/player-type parameters a shot
// counter needs, play modes, team lines and shows (ball and players with their kick/tackle
// counters). Lines it does not understand are skipped and counted, never fatal.
#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace fullback::match {

/// The server parameters the log readers need (values from `(server_param ...)`; rcssserver
/// defaults until that line is seen).
struct RcgParams {
  double ball_decay = 0.94;
  double ball_rand = 0.05;
  double ball_size = 0.085;
  double goal_width = 14.02;
  double player_size = 0.3;      ///< default type; heterogeneous types override
  double kickable_margin = 0.7;  ///< default type
};

/// One heterogeneous player type: the sizes that make its kickable area, and the two numbers a
/// replay shows for it.
struct RcgPlayerType {
  double player_size = 0.3;
  double kickable_margin = 0.7;
  double player_speed_max = 1.05;
  double stamina_inc_max = 45;
};

enum class RcgSide : std::uint8_t { Left, Right };

struct RcgPlayer {
  bool present = false;   ///< listed in this show
  int type = 0;
  unsigned state = 0;     ///< monitor state bits (0 = not on the field)
  double x = 0, y = 0, vx = 0, vy = 0;
  double body = 0;        ///< global body direction, degrees
  double neck = 0;        ///< relative to the body, degrees
  double view_width = 0;  ///< visible angle of `(v h|l W)`, degrees; 0 when absent
  bool view_low = false;  ///< low view quality
  double stamina = -1;    ///< first number of `(s ...)`; -1 when absent
  int kick_count = 0;     ///< first number of `(c ...)`
  int tackle_count = 0;   ///< ninth number of `(c ...)`
};

/// A `(show T ...)` line. Players are in fixed slots: left 1..11 at 0..10, right 1..11 at 11..21.
struct RcgShow {
  static constexpr int kSlots = 22;
  int time = 0;
  double ball_x = 0, ball_y = 0, ball_vx = 0, ball_vy = 0;
  std::array<RcgPlayer, kSlots> players{};

  static constexpr int slot(RcgSide side, int unum) { return (side == RcgSide::Right ? 11 : 0) + unum - 1; }
  static constexpr RcgSide side_of(int slot) { return slot < 11 ? RcgSide::Left : RcgSide::Right; }
};

/// Receives the understood lines in file order. The views and the show are valid only during
/// the call.
class RcgHandler {
 public:
  virtual ~RcgHandler() = default;
  virtual void on_server_param(const RcgParams& /*params*/) {}
  virtual void on_player_type(int /*id*/, const RcgPlayerType& /*type*/) {}
  virtual void on_playmode(int /*time*/, std::string_view /*mode*/) {}
  virtual void on_team(int /*time*/, std::string_view /*left*/, std::string_view /*right*/, int /*score_l*/,
                       int /*score_r*/) {}
  virtual void on_show(const RcgShow& /*show*/) {}
};

struct RcgReadStats {
  int version = 0;       ///< 5 or 6 once the header is read
  long lines = 0;        ///< every line, including the header and skipped ones
  long shows = 0;
  long skipped = 0;      ///< malformed, truncated, too long or unknown lines
};

/// Parses one line at a time; keeps no copy of the lines. The first non-empty line must be the
/// `ULG5`/`ULG6` header, otherwise every line is skipped and header_ok() stays false.
class RcgParser {
 public:
  static constexpr std::size_t kMaxLine = 1 << 20;  ///< longer lines are skipped

  explicit RcgParser(RcgHandler& handler) : handler_(handler) {}

  /// One line without its newline (a trailing CR is ignored). Returns false if it was skipped.
  bool feed_line(std::string_view line);
  /// Counts a line the caller could not deliver (longer than kMaxLine).
  void skip_line() {
    ++stats_.lines;
    ++stats_.skipped;
  }

  bool header_ok() const { return stats_.version != 0; }
  /// The first non-empty line was not a ULG5/ULG6 header: nothing more is read.
  bool rejected() const { return rejected_; }
  const RcgReadStats& stats() const { return stats_; }

 private:
  bool parse_show(std::string_view line);
  bool parse_server_param(std::string_view line);
  bool parse_player_type(std::string_view line);
  bool parse_playmode(std::string_view line);
  bool parse_team(std::string_view line);

  RcgHandler& handler_;
  RcgReadStats stats_;
  RcgShow show_;
  RcgParams params_;
  bool rejected_ = false;
};

struct RcgReadResult {
  bool ok = false;       ///< the file opened and had a ULG5/ULG6 header
  std::string error;     ///< why not, naming the file
  RcgReadStats stats;
};

/// Streams a .rcg file through a parser (64 KiB read buffer, one reused line buffer).
RcgReadResult read_rcg(const std::string& path, RcgHandler& handler);
/// The same over text in memory (tests).
RcgReadResult read_rcg_text(std::string_view text, RcgHandler& handler);

}  // namespace fullback::match
