#include <fullback/replay/frame_log.h>

#include <cmath>
#include <cstdio>
#include <memory>

namespace fullback::replay {
namespace {

std::int32_t q(double v, double scale) { return static_cast<std::int32_t>(std::lround(v * scale)); }

class Collector final : public match::RcgHandler {
 public:
  explicit Collector(FrameLog& log) : log_(log) {}
  void on_server_param(const match::RcgParams& p) override { log_.params = p; }
  void on_player_type(int id, const match::RcgPlayerType& t) override { log_.types[id] = t; }
  void on_playmode(int time, std::string_view mode) override {
    log_.modes.push_back({log_.frames, time, std::string(mode)});
  }
  void on_team(int time, std::string_view l, std::string_view r, int sl, int sr) override {
    log_.teams.push_back({log_.frames, time, std::string(l), std::string(r), sl, sr});
  }
  void on_show(const match::RcgShow& show) override {
    const std::size_t at = log_.values.size();
    log_.values.resize(at + FrameLog::kColumns);
    quantise_show(show, log_.values.data() + at);
    ++log_.frames;
  }

 private:
  FrameLog& log_;
};

void finish(FrameLog& log, const match::RcgReadResult& r, const std::string& what) {
  log.stats = r.stats;
  if (!r.ok) {
    log.error = r.error;
    return;
  }
  if (log.frames == 0) {
    log.error = what + ": no readable show line (" + std::to_string(r.stats.lines) + " lines, " +
                std::to_string(r.stats.skipped) + " unreadable)";
    return;
  }
  log.ok = true;
}

}  // namespace

void quantise_show(const match::RcgShow& show, std::int32_t* row) {
  row[0] = show.time;
  row[1] = q(show.ball_x, 100);
  row[2] = q(show.ball_y, 100);
  for (int s = 0; s < FrameLog::kSlots; ++s) {
    const match::RcgPlayer& p = show.players[static_cast<std::size_t>(s)];
    std::int32_t* f = row + FrameLog::column(s, FrameLog::State);
    if (!p.present) {
      f[FrameLog::State] = -1;
      for (int k = 1; k < FrameLog::kSlotFields; ++k) f[k] = 0;
      continue;
    }
    f[FrameLog::State] = static_cast<std::int32_t>(p.state & 0x7fffffff);
    f[FrameLog::Type] = p.type;
    f[FrameLog::X] = q(p.x, 100);
    f[FrameLog::Y] = q(p.y, 100);
    f[FrameLog::Body] = q(p.body, 10);
    f[FrameLog::Neck] = q(p.neck, 10);
    f[FrameLog::View] = q(p.view_width, 1) * (p.view_low ? -1 : 1);
    f[FrameLog::Stamina] = p.stamina < 0 ? -1 : q(p.stamina, 1);
  }
}

FrameLog load_frame_log(const std::string& path) {
  FrameLog log;
  Collector c(log);
  const match::RcgReadResult r = match::read_rcg(path, c);
  finish(log, r, path);
  // A writer that stopped mid-line leaves no final newline (the reader skips that line).
  if (std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose); f) {
    if (std::fseek(f.get(), -1, SEEK_END) == 0) log.cut_off = std::fgetc(f.get()) != '\n';
  }
  return log;
}

FrameLog load_frame_log_text(std::string_view text) {
  FrameLog log;
  Collector c(log);
  const match::RcgReadResult r = match::read_rcg_text(text, c);
  finish(log, r, "game log text");
  log.cut_off = !text.empty() && text.back() != '\n';
  return log;
}

}  // namespace fullback::replay
