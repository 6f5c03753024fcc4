#include <fullback/match/shot_counter.h>

#include <cmath>

namespace fullback::match {

namespace {

constexpr double kGoalLineX = 52.5;  // pitch_length / 2: a constant of rcssserver, not a parameter

int side_index(int slot) { return RcgShow::side_of(slot) == RcgSide::Left ? 0 : 1; }

}  // namespace

void ShotCounter::on_server_param(const RcgParams& params) {
  params_ = params;
  types_.fill(RcgPlayerType{params.player_size, params.kickable_margin});
}

void ShotCounter::on_player_type(int id, const RcgPlayerType& type) {
  if (id >= 0 && id < kMaxTypes) types_[id] = type;
}

void ShotCounter::on_playmode(int /*time*/, std::string_view mode) {
  ++mode_serial_;
  if (mode == "goal_l") mode_ = Mode::GoalLeft;
  else if (mode == "goal_r") mode_ = Mode::GoalRight;
  else if (mode == "before_kick_off" || mode == "half_time" || mode == "time_up" || mode == "time_over")
    mode_ = Mode::Stopped;
  else mode_ = Mode::Playable;
  pending_goal_ = mode_ == Mode::GoalLeft || mode_ == Mode::GoalRight;
}

double ShotCounter::kickable_area(int type) const {
  const RcgPlayerType& t =
      type >= 0 && type < kMaxTypes ? types_[type] : RcgPlayerType{params_.player_size, params_.kickable_margin};
  return t.player_size + params_.ball_size + t.kickable_margin;
}

void ShotCounter::kick_event(int slot, const RcgShow& before, const RcgShow& after) {
  ++stats_.kicks;
  const double dir = side_index(slot) == 0 ? 1.0 : -1.0;
  const double decay = params_.ball_decay;
  const double vx = after.ball_vx / decay, vy = after.ball_vy / decay;  // the kick's first step
  bool shot = false, on_target = false;
  double y = 0;
  const double toward = vx * dir;
  const double distance = (kGoalLineX * dir - before.ball_x) * dir;
  if (toward > 1e-9 && distance >= 0) {
    // The path factor the ball needs, against the most it covers within max_flight_cycles.
    const double needed = distance / toward;
    const double reach = (1.0 - std::pow(decay, opt_.max_flight_cycles)) / (1.0 - decay);
    if (needed <= reach) {
      y = before.ball_y + vy * needed;
      shot = std::abs(y) <= params_.goal_width / 2 + opt_.goal_margin;
      on_target = std::abs(y) <= params_.goal_width / 2;
    }
  }
  SideShots& s = stats_.side[side_index(slot)];
  LastKick& last = last_[side_index(slot)];
  if (last.slot == slot && last.shot && before.time - last.time <= opt_.repeat_window_cycles) {
    // The same player again with no one else touching the ball: still the same shot.
    if (on_target && !last.on_target) {
      ++s.on_target;
      last.on_target = true;
    }
  } else {
    last.shot = shot;
    last.on_target = on_target;
    if (shot) ++s.shots;
    if (on_target) ++s.on_target;
    if (shot) on_shot({before.time, RcgShow::side_of(slot), slot % 11 + 1, y, on_target, false});
  }
  last.slot = slot;
  last.time = before.time;
}

void ShotCounter::on_show(const RcgShow& show) {
  const bool consecutive = have_prev_ && (show.time == prev_.time || show.time == prev_.time + 1);
  if (consecutive && prev_mode_ == Mode::Playable) {
    std::array<int, RcgShow::kSlots> kickers{};
    int n = 0;
    for (int i = 0; i < RcgShow::kSlots; ++i) {
      const RcgPlayer& a = prev_.players[i];
      const RcgPlayer& b = show.players[i];
      if (!a.present || !b.present || b.kick_count <= a.kick_count) continue;
      if (std::hypot(a.x - prev_.ball_x, a.y - prev_.ball_y) > kickable_area(a.type) + opt_.kick_tolerance) continue;
      kickers[n++] = i;
    }
    if (n == 0 && mode_serial_ == prev_serial_) {
      const double decay = params_.ball_decay;
      const double jump = std::hypot(show.ball_vx - prev_.ball_vx * decay, show.ball_vy - prev_.ball_vy * decay);
      const double noise = 2 * params_.ball_rand * std::hypot(prev_.ball_vx, prev_.ball_vy);
      if (jump > opt_.velocity_jump + noise) {
        int nearest = -1;
        double best = 0;
        for (int i = 0; i < RcgShow::kSlots; ++i) {
          const RcgPlayer& a = prev_.players[i];
          if (!a.present || a.state == 0) continue;
          const double d = std::hypot(a.x - prev_.ball_x, a.y - prev_.ball_y);
          if (d <= kickable_area(a.type) + opt_.kick_tolerance && (nearest < 0 || d < best)) {
            nearest = i;
            best = d;
          }
        }
        if (nearest >= 0) kickers[n++] = nearest;
      }
    }
    if (n > 0) {
      // A side with no kicker in this cycle: the other side touched the ball after its last kick.
      bool kicked[2] = {false, false};
      for (int k = 0; k < n; ++k) kicked[side_index(kickers[k])] = true;
      for (int side = 0; side < 2; ++side)
        if (!kicked[side]) last_[side] = LastKick{};
      for (int k = 0; k < n; ++k) kick_event(kickers[k], prev_, show);
    }
  }
  if (pending_goal_) {
    pending_goal_ = false;
    const int scorer = mode_ == Mode::GoalLeft ? 0 : 1;
    const LastKick& last = last_[scorer];
    if (last.slot >= 0) {  // the scoring side kicked last (possibly together with the other side)
      SideShots& s = stats_.side[scorer];
      if (!last.shot) {
        ++s.shots;
        on_shot({last.time, RcgShow::side_of(last.slot), last.slot % 11 + 1, 0, true, true});
      }
      if (!last.shot || !last.on_target) ++s.on_target;
      ++s.goals;
    }
  }
  if (mode_serial_ != prev_serial_) last_ = {};  // a new play mode starts a new shot
  prev_ = show;
  have_prev_ = true;
  prev_mode_ = mode_;
  prev_serial_ = mode_serial_;
}

namespace {

class ReportHandler : public ShotCounter {
 public:
  explicit ReportHandler(const ShotOptions& o, RcgShotReport& r) : ShotCounter(o), report_(r) {}
  void on_team(int, std::string_view left, std::string_view right, int score_l, int score_r) override {
    report_.left_team.assign(left);
    report_.right_team.assign(right);
    report_.score_left = score_l;
    report_.score_right = score_r;
  }
  void on_show(const RcgShow& show) override {
    ShotCounter::on_show(show);
    report_.last_time = show.time;
  }

 private:
  RcgShotReport& report_;
};

}  // namespace

RcgShotReport count_shots(const std::string& path, const ShotOptions& options) {
  RcgShotReport r;
  ReportHandler h(options, r);
  r.read = read_rcg(path, h);
  r.shots = h.stats();
  return r;
}

RcgShotReport count_shots_text(std::string_view text, const ShotOptions& options) {
  RcgShotReport r;
  ReportHandler h(options, r);
  r.read = read_rcg_text(text, h);
  r.shots = h.stats();
  return r;
}

}  // namespace fullback::match
