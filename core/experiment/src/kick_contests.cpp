#include <fullback/experiment/kick_contests.h>

#include <cmath>

namespace fullback::experiment {

using match::RcgShow;

void KickContestCounter::on_player_type(int id, const match::RcgPlayerType& type) {
  if (!have_types_) {
    types_.fill(match::RcgPlayerType{params_.player_size, params_.kickable_margin});
    have_types_ = true;
  }
  if (id >= 0 && id < kMaxTypes) types_[static_cast<std::size_t>(id)] = type;
}

void KickContestCounter::on_playmode(int /*time*/, std::string_view mode) {
  playable_ = !(mode == "before_kick_off" || mode == "half_time" || mode == "time_up" || mode == "time_over" ||
                mode == "goal_l" || mode == "goal_r");
  open_ = false;  // a stoppage ends the duel undecided
}

double KickContestCounter::kickable_area(int type) const {
  const match::RcgPlayerType t = have_types_ && type >= 0 && type < kMaxTypes
                                     ? types_[static_cast<std::size_t>(type)]
                                     : match::RcgPlayerType{params_.player_size, params_.kickable_margin};
  return t.player_size + params_.ball_size + t.kickable_margin;
}

void KickContestCounter::on_show(const RcgShow& show) {
  const bool consecutive = have_prev_ && (show.time == prev_.time || show.time == prev_.time + 1);
  if (consecutive && prev_playable_ && playable_) {
    std::array<bool, 2> kicked{};
    for (int i = 0; i < RcgShow::kSlots; ++i) {
      const match::RcgPlayer& a = prev_.players[static_cast<std::size_t>(i)];
      const match::RcgPlayer& b = show.players[static_cast<std::size_t>(i)];
      if (!a.present || !b.present || b.kick_count <= a.kick_count) continue;
      if (std::hypot(a.x - prev_.ball_x, a.y - prev_.ball_y) > kickable_area(a.type) + opt_.kick_tolerance) continue;
      kicked[RcgShow::side_of(i) == match::RcgSide::Left ? 0 : 1] = true;
    }
    if (open_ && prev_.time - open_time_ > opt_.decide_cycles) open_ = false;
    if (kicked[0] && kicked[1]) {
      ++stats_.contests;  // a new duel; one still open stays undecided
      open_ = true;
      open_time_ = prev_.time;
    } else if (open_ && (kicked[0] || kicked[1])) {
      ++stats_.won[kicked[0] ? 0 : 1];
      open_ = false;
    }
  } else if (have_prev_ && !consecutive) {
    open_ = false;
  }
  prev_ = show;
  prev_playable_ = playable_;
  have_prev_ = true;
}

namespace {
KickContestReport finish(const match::RcgReadResult& r, const KickContestCounter& c) {
  KickContestReport out;
  out.ok = r.ok;
  out.error = r.error;
  out.stats = c.stats();
  return out;
}
}  // namespace

KickContestReport count_kick_contests(const std::string& path, const KickContestOptions& o) {
  KickContestCounter c(o);
  return finish(match::read_rcg(path, c), c);
}

KickContestReport count_kick_contests_text(std::string_view text, const KickContestOptions& o) {
  KickContestCounter c(o);
  return finish(match::read_rcg_text(text, c), c);
}

}  // namespace fullback::experiment
