#include <fullback/world/belief_recorder.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>

#include <fullback/sdk/geom/angle.h>

namespace fullback::world {
namespace {

/// Appends text to a fixed buffer; the caller guarantees the room (kMaxRecordBytes).
class Writer {
 public:
  explicit Writer(char* p) : begin_(p), p_(p) {}
  Writer& ch(char c) {
    *p_++ = c;
    return *this;
  }
  Writer& integer(long v) {
    p_ = std::to_chars(p_, p_ + 24, v).ptr;
    return *this;
  }
  /// Two decimals, clamped to a range any field coordinate or angle fits in.
  Writer& fixed2(double v) {
    if (!std::isfinite(v)) v = 0;
    v = std::fmax(-9999.0, std::fmin(9999.0, v));
    p_ = std::to_chars(p_, p_ + 24, v, std::chars_format::fixed, 2).ptr;
    return *this;
  }
  Writer& sp() { return ch(' '); }
  std::size_t size() const { return static_cast<std::size_t>(p_ - begin_); }

 private:
  char* begin_;
  char* p_;
};

int count_of(int c) { return c < 0 ? 0 : c > kNeverSeen ? kNeverSeen : c; }

}  // namespace

std::string BeliefRecorder::open(const std::string& path, Side side, int unum, std::string_view team) {
  close();
  file_ = std::fopen(path.c_str(), "wb");
  if (!file_) return "cannot write the belief log " + path + ": " + std::strerror(errno);
  buf_.assign(kBufferBytes, '\0');
  used_ = 0;
  records_ = 0;
  std::string head = "fullback-belief 1 ";
  head += side_char(side);
  head += ' ' + std::to_string(unum) + ' ' + std::string(team) + '\n';
  std::memcpy(buf_.data(), head.data(), head.size());
  used_ = head.size();
  return {};
}

std::size_t BeliefRecorder::format_record(const WorldState& wm, int receiver, char* out) {
  const double s = side_sign(wm.self.side);  // own-team frame -> global
  const double turn = s < 0 ? 180.0 : 0.0;
  Writer w(out);
  w.integer(wm.time).sp();
  w.fixed2(s * wm.self.pos.x).sp().fixed2(s * wm.self.pos.y).sp();
  w.fixed2(normalize_deg(wm.self.body + turn)).sp().fixed2(wm.self.neck).sp();
  w.integer(std::lround(visible_angle_deg(wm.self.view_width))).sp().integer(count_of(wm.self.pos_count)).sp();
  w.fixed2(s * wm.ball.pos.x).sp().fixed2(s * wm.ball.pos.y).sp().integer(count_of(wm.ball.pos_count)).sp();
  w.integer(receiver).sp();
  const int n = wm.player_count < 0 ? 0 : wm.player_count > kMaxPlayers ? kMaxPlayers : wm.player_count;
  w.integer(n);
  for (int i = 0; i < n; ++i) {
    const PlayerInfo& p = wm.players[static_cast<std::size_t>(i)];
    w.sp().ch(side_char(p.side)).integer(p.unum >= 0 && p.unum <= 11 ? p.unum : 0).sp();
    w.fixed2(s * p.pos.x).sp().fixed2(s * p.pos.y).sp().integer(count_of(p.pos_count));
  }
  w.ch('\n');
  return w.size();
}

void BeliefRecorder::record(const WorldState& wm, int receiver) {
  if (!file_) return;
  if (used_ + kMaxRecordBytes > buf_.size()) flush();
  used_ += format_record(wm, receiver, buf_.data() + used_);
  ++records_;
}

void BeliefRecorder::flush() {
  if (!file_ || used_ == 0) return;
  std::fwrite(buf_.data(), 1, used_, file_);
  std::fflush(file_);
  used_ = 0;
  ++flushes_;
}

void BeliefRecorder::close() {
  if (!file_) return;
  flush();
  std::fclose(file_);
  file_ = nullptr;
}

}  // namespace fullback::world
