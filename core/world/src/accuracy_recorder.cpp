#include <fullback/world/accuracy_recorder.h>

#include <cmath>

#include <fullback/sdk/geom/angle.h>

namespace fullback::world {

namespace {

AccuracyRow self_row(const WorldState& wm, const WorldState& truth, bool seen) {
  AccuracyRow r{};
  r.time = truth.time;
  r.kind = AccuracyRow::Kind::Self;
  r.side = truth.self.side;
  r.unum = truth.self.unum;
  r.seen = seen;
  r.pos_count = wm.self.pos_count;
  r.vel_count = wm.self.vel_count;
  r.pos_err = wm.self.pos.dist(truth.self.pos);
  r.vel_err = wm.self.vel.dist(truth.self.vel);
  r.body_err = angle_diff_deg(wm.self.body, truth.self.body);
  return r;
}

AccuracyRow ball_row(const WorldState& wm, const WorldState& truth, bool seen) {
  AccuracyRow r{};
  r.time = truth.time;
  r.kind = AccuracyRow::Kind::Ball;
  r.seen = seen;
  r.true_dist = truth.ball.pos.dist(truth.self.pos);
  r.pos_count = wm.ball.pos_count;
  r.vel_count = wm.ball.vel_count;
  if (wm.ball.pos_valid()) {
    r.pos_err = wm.ball.pos.dist(truth.ball.pos);
    r.vel_err = wm.ball.vel.dist(truth.ball.vel);
  }
  return r;
}

/// For each true player, the WM player compared with it (-1: none): identified matches first,
/// then anonymous memories to the nearest unclaimed truth within 5 m.
std::array<int, kMaxPlayers> match_players(const WorldState& wm, const WorldState& truth) {
  std::array<int, kMaxPlayers> match{};
  match.fill(-1);
  std::array<bool, kMaxPlayers> used{};
  for (int i = 0; i < truth.player_count; ++i) {
    const PlayerInfo& tp = truth.players[static_cast<std::size_t>(i)];
    for (int j = 0; j < wm.player_count; ++j) {
      const PlayerInfo& wp = wm.players[static_cast<std::size_t>(j)];
      if (!used[static_cast<std::size_t>(j)] && wp.unum == tp.unum && wp.side == tp.side && wp.unum > 0) {
        match[static_cast<std::size_t>(i)] = j;
        used[static_cast<std::size_t>(j)] = true;
        break;
      }
    }
  }
  for (int i = 0; i < truth.player_count; ++i) {
    if (match[static_cast<std::size_t>(i)] >= 0) continue;
    const PlayerInfo& tp = truth.players[static_cast<std::size_t>(i)];
    int best = -1;
    double best_d = 5.0;
    for (int j = 0; j < wm.player_count; ++j) {
      const PlayerInfo& wp = wm.players[static_cast<std::size_t>(j)];
      if (used[static_cast<std::size_t>(j)] || wp.unum > 0) continue;
      if (wp.side != Side::Neutral && wp.side != tp.side) continue;
      const double d = wp.pos.dist(tp.pos);
      if (d < best_d) { best_d = d; best = j; }
    }
    if (best >= 0) {
      match[static_cast<std::size_t>(i)] = best;
      used[static_cast<std::size_t>(best)] = true;
    }
  }
  return match;
}

AccuracyRow player_row(const WorldState& wm, const WorldState& truth, bool seen, const PlayerInfo& tp, int j) {
  AccuracyRow r{};
  r.time = truth.time;
  r.kind = AccuracyRow::Kind::Player;
  r.side = tp.side;
  r.unum = tp.unum;
  r.seen = seen;
  r.true_dist = tp.pos.dist(truth.self.pos);
  if (j < 0) {
    r.pos_count = kNeverSeen;
    r.vel_count = kNeverSeen;
    return r;
  }
  const PlayerInfo& wp = wm.players[static_cast<std::size_t>(j)];
  r.identified = wp.unum == tp.unum && wp.side == tp.side;
  r.pos_count = wp.pos_count;
  r.vel_count = wp.vel_count;
  r.pos_err = wp.pos.dist(tp.pos);
  r.vel_err = wp.vel.dist(tp.vel);
  r.body_err = wp.body_count < kNeverSeen ? angle_diff_deg(wp.body, tp.body) : -1.0;
  return r;
}

}  // namespace

int compare_world_states(const WorldState& wm, const WorldState& truth, bool seen,
                         std::array<AccuracyRow, 2 + kMaxPlayers + 1>& out) {
  int n = 0;
  out[static_cast<std::size_t>(n++)] = self_row(wm, truth, seen);
  out[static_cast<std::size_t>(n++)] = ball_row(wm, truth, seen);
  const std::array<int, kMaxPlayers> match = match_players(wm, truth);
  for (int i = 0; i < truth.player_count && n < static_cast<int>(out.size()); ++i)
    out[static_cast<std::size_t>(n++)] =
        player_row(wm, truth, seen, truth.players[static_cast<std::size_t>(i)], match[static_cast<std::size_t>(i)]);
  for (int i = 0; i < n; ++i) out[static_cast<std::size_t>(i)].play_on = truth.play_mode == PlayMode::PlayOn;
  return n;
}

AccuracyRecorder::AccuracyRecorder(std::ostream& csv) : os_(&csv) {
  *os_ << "time,kind,id,seen,ident,true_dist,pos_count,vel_count,pos_err,vel_err,body_err,play_on\n";
}

void AccuracyRecorder::write_row(std::ostream& os, const AccuracyRow& r) {
  const char* kind = r.kind == AccuracyRow::Kind::Self ? "self" : r.kind == AccuracyRow::Kind::Ball ? "ball" : "player";
  os << r.time << ',' << kind << ',';
  if (r.kind == AccuracyRow::Kind::Ball) os << "b";
  else os << side_char(r.side) << r.unum;
  os << ',' << (r.seen ? 1 : 0) << ',' << (r.identified ? 1 : 0) << ',' << r.true_dist << ',' << r.pos_count << ',' << r.vel_count << ',' << r.pos_err
     << ',' << r.vel_err << ',' << r.body_err << ',' << (r.play_on ? 1 : 0) << '\n';
}

void AccuracyRecorder::record(const WorldState& wm, const WorldState& truth, bool seen) {
  const int n = compare_world_states(wm, truth, seen, rows_);
  for (int i = 0; i < n; ++i) write_row(*os_, rows_[static_cast<std::size_t>(i)]);
}

}  // namespace fullback::world
