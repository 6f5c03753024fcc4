// tactical (view): chooses the view width by the ball's distance (wide far, narrow near: more
// frequent sees when it matters) and turns the neck to keep the ball in view when it is near,
// stale, ours to intercept, or just kicked by us; otherwise it scans the least recently seen
// directions, kept in a 72-sector staleness map updated from the view each cycle.
//
// The view slot gets this cycle's commands and the kick slot's decision: after a kick it follows
// the ball's new direction (computed from the kick command actually sent). A kick plugin that wants to look at its
// planned pass target before the kick turns the neck itself (Actions::look_at_dir); with
// `kick_neck` the view keeps that neck and only chooses the width. A ball within the visible
// distance is sensed whatever the face, so the neck is then free to scan (`feel_ball`).
//
// With `guide_predictor` (receiver_guide.h) the holder asks the pass predictor whom it would pass
// to; when that teammate was seen more than `guide_stale_count` cycles ago, it looks at him this
// cycle (the narrowest view that reaches him) instead of the rules below. No shot or clearance
// decided by the kick slot this cycle is guided (the view gets the KickDecision).
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include <fullback/sdk/geom/angle.h>
#include <fullback/sdk/plugin.h>
#include <fullback/sdk/skills/intercept_table.h>
#include <fullback/sdk/skills/physics.h>

#include "receiver_guide.h"
#include "view_staleness.h"

namespace {

using namespace fullback;
using view::kSectors;
using view::StalenessMap;

class TacticalView final : public ViewBehaviour {
 public:
  static constexpr std::array kParams{
      ParamSpec{"near_dist", "double", "10", "ball closer than this (m): always keep it in view"},
      ParamSpec{"stale_count", "int", "3", "ball unseen for this many cycles: look where it should be"},
      ParamSpec{"lost_count", "int", "30", "ball unseen longer: its estimate is useless, scan instead"},
      ParamSpec{"track_fastest", "bool", "true", "keep the ball in view when we are the fastest teammate to it"},
      ParamSpec{"narrow_dist", "double", "20", "ball within this (m): narrow view (a see every cycle)"},
      ParamSpec{"wide_dist", "double", "40", "ball beyond this (m): wide view; normal in between"},
      ParamSpec{"ball_margin", "double", "10", "degrees the tracked ball stays inside the cone edge"},
      ParamSpec{"follow_kick", "bool", "true", "after our kick, look along the ball's new direction"},
      ParamSpec{"kick_look_cycles", "int", "10", "looks at where the kicked ball is after this many cycles"},
      ParamSpec{"scan_shrink", "double", "7.5", "degrees cut off each side of the cone when scoring a scan"},
      ParamSpec{"pitch_check", "bool", "true", "scans ignore directions that point off the pitch"},
      ParamSpec{"kick_neck", "bool", "true", "keep a neck turn the kick slot made this cycle (look at its pass target)"},
      ParamSpec{"feel_ball", "bool", "true", "ball within the visible distance next cycle: scan, it is sensed anyway"},
      ParamSpec{"holder_scan_forward", "double", "1.0", "holding the ball: extra scan weight of directions towards their goal"},
      ParamSpec{"guide_predictor", "string", "", "predictor (with a guide_output distribution) guiding the holder's view; empty: off"},
      ParamSpec{"guide_output", "string", "pass_unum", "the predictor's receiver distribution over shirts 1..11 (pass_unum: given a pass)"},
      ParamSpec{"guide_stale_count", "int", "2", "predicted receiver seen more cycles ago than this: look at him"},
      ParamSpec{"guide_min_probability", "double", "0", "only a prediction at least this likely guides the view"},
      ParamSpec{"guide_near_ball", "double", "0", "teammates this close to the ball (m) also query the predictor; 0: the holder only"},
  };

  TacticalView(const PluginContext& ctx, const Params& p)
      : near_dist_(p.get<double>("near_dist", {.min = 0, .max = 120, .fallback = 10})),
        stale_count_(p.get<int>("stale_count", {.min = 1, .max = 100, .fallback = 3})),
        lost_count_(p.get<int>("lost_count", {.min = 1, .max = 1000, .fallback = 30})),
        track_fastest_(p.get<bool>("track_fastest", {.fallback = true})),
        narrow_dist_(p.get<double>("narrow_dist", {.min = 0, .max = 120, .fallback = 20})),
        wide_dist_(p.get<double>("wide_dist", {.min = 0, .max = 120, .fallback = 40})),
        ball_margin_(p.get<double>("ball_margin", {.min = 0, .max = 60, .fallback = 10})),
        follow_kick_(p.get<bool>("follow_kick", {.fallback = true})),
        kick_look_cycles_(p.get<int>("kick_look_cycles", {.min = 1, .max = 50, .fallback = 10})),
        scan_shrink_(p.get<double>("scan_shrink", {.min = 0, .max = 25, .fallback = 7.5})),
        pitch_check_(p.get<bool>("pitch_check", {.fallback = true})),
        kick_neck_(p.get<bool>("kick_neck", {.fallback = true})),
        feel_ball_(p.get<bool>("feel_ball", {.fallback = true})),
        holder_forward_(p.get<double>("holder_scan_forward", {.min = 0, .max = 10, .fallback = 1.0})),
        guide_(ctx, p) {
    if (lost_count_ <= stale_count_)
      throw ParamError(p.find("lost_count") ? p.find("lost_count")->where.str() + ": key 'lost_count' for " + p.owner() +
                                                  " must be greater than stale_count (" + std::to_string(stale_count_) + ")"
                                            : p.table_pos().str() + ": stale_count for " + p.owner() + " must be below lost_count (" +
                                                  std::to_string(lost_count_) + ")");
    if (wide_dist_ < narrow_dist_)
      throw ParamError(p.table_pos().str() + ": wide_dist for " + p.owner() + " must not be below narrow_dist");
  }

  ViewDecision decide(const WorldView& w, const CommandSet& body, const KickDecision* kick) override {
    const WorldState& ws = w.state();
    const SelfInfo& me = w.self();
    const ServerParams& sp = w.server_params();
    update_map(ws);

    // Where the body and the player will be when the next see arrives.
    double body_next = me.body;
    if (const auto* t = std::get_if<Turn>(&body.body))
      body_next += skills::turn_angle_for_moment(sp, w.self_type(), t->moment, me.vel.length());
    const Vec2 self_next = me.pos + me.vel;

    const BallInfo& ball = w.ball();
    const bool ball_known = ball.pos_valid() && ball.pos_count < lost_count_;
    const double ball_dist = ball_known ? self_next.dist(ball.pos + ball.vel) : std::numeric_limits<double>::infinity();

    ViewDecision d;
    d.turn_neck = true;
    d.width = width_for(w, ball_dist);
    const double half = visible_angle_deg(d.width, sp.visible_angle) * 0.5;
    const double lo = body_next + sp.minneckang, hi = body_next + sp.maxneckang;
    const bool holding = w.kickable();
    fill_weights(self_next, holding ? holder_forward_ : 0.0);

    if (kick_neck_ && holding && body.turn_neck) {
      d.turn_neck = false;  // the kick slot looks where it means to play the ball
      return d;
    }

    if (const PlayerInfo* r = guide_.stale_receiver(w, kick, lost_count_)) {
      if (look_at(w, r->pos + r->vel, self_next, lo, hi, d)) return d;
    }

    if (const auto* k = std::get_if<Kick>(&body.body); k && follow_kick_ && ball.pos_valid()) {
      const Vec2 rel = skills::to_body_frame(ball.pos, me.pos, me.body);
      const double rate = skills::kick_power_rate(sp, w.self_type(), rel);
      const Vec2 vel = skills::ball_velocity_after_kick(sp, ball.vel, Vec2::polar(k->power * rate, me.body + k->dir));
      const Vec2 where = skills::inertia_point(ball.pos, vel, kick_look_cycles_, sp.ball_decay);
      // A kick that keeps the ball at the feet (holding it, a short dribble touch) leaves it
      // within the visible distance, sensed whatever the face: scan. Following it pinned a
      // holder's face on his ball for tens of cycles while their players closed in unseen.
      if (feel_ball_ && where.dist(self_next) < sp.visible_distance - 0.5) {
        d.face_dir = best_scan(half, lo, hi);
        return d;
      }
      d.face_dir = keep_in_view((where - self_next).dir_deg(), half, lo, hi);
      return d;
    }
    const bool felt = feel_ball_ && ball.pos_count == 0 && ball_dist < sp.visible_distance - 0.5;
    if (ball_known && !felt && !special_mode(w) && track_ball(w, ball_dist)) {
      d.face_dir = keep_in_view((ball.pos + ball.vel - self_next).dir_deg(), half, lo, hi);
      return d;
    }
    d.face_dir = best_scan(half, lo, hi);
    return d;
  }

 private:
  /// Sees `target` next cycle with the narrowest view whose reachable cone keeps it ball_margin
  /// inside (narrow: a see every cycle); false when no width reaches it.
  bool look_at(const WorldView& w, Vec2 target, Vec2 self_next, double lo, double hi, ViewDecision& d) const {
    const double dir = (target - self_next).dir_deg();
    const double rel = normalize_deg(dir - (lo + hi) * 0.5);
    const double unwrapped = (lo + hi) * 0.5 + rel;
    const double miss = std::fabs(unwrapped - std::clamp(unwrapped, lo, hi));
    for (ViewWidth width : {ViewWidth::Narrow, ViewWidth::Normal, ViewWidth::Wide}) {
      const double half = visible_angle_deg(width, w.server_params().visible_angle) * 0.5;
      if (miss > half - ball_margin_) continue;
      d.width = width;
      d.turn_neck = true;
      d.face_dir = keep_in_view(dir, half, lo, hi);
      return true;
    }
    return false;
  }

  static bool special_mode(const WorldView& w) {
    const PlayMode m = w.play_mode();
    return w.is_before_kick_off() || m == PlayMode::Goal_l || m == PlayMode::Goal_r || m == PlayMode::TimeOver;
  }

  ViewWidth width_for(const WorldView& w, double ball_dist) const {
    if (special_mode(w)) return ViewWidth::Wide;
    if (ball_dist > wide_dist_) return ViewWidth::Wide;
    if (ball_dist > narrow_dist_) return ViewWidth::Normal;
    return ViewWidth::Narrow;
  }

  bool track_ball(const WorldView& w, double ball_dist) {
    if (ball_dist < near_dist_ || w.ball().pos_count >= stale_count_) return true;
    if (!track_fastest_ || !w.is_play_on()) return false;
    table_.refresh(w.state());
    const int self = table_.self_steps();
    const auto mate = table_.first_teammate();
    return self >= 0 && (!mate.valid() || self <= mate.steps);
  }

  /// Ages the map once per cycle and marks the cone the current face looked into.
  void update_map(const WorldState& ws) {
    if (ws.time == last_time_ && ws.stoppage_steps == last_stoppage_) return;
    last_time_ = ws.time;
    last_stoppage_ = ws.stoppage_steps;
    map_.age();
    const double visible = ws.params ? ws.params->server.visible_angle : 90.0;
    map_.mark_seen(ws.self.face, visible_angle_deg(ws.self.view_width, visible) * 0.5);
  }

  /// Directions pointing off the pitch (20 m ahead outside it by more than 5 m) do not count;
  /// `forward` adds weight to directions towards their goal (up to 1 + forward straight at it).
  void fill_weights(Vec2 self_next, double forward) {
    const double goal_dir = (Vec2{52.5, 0.0} - self_next).dir_deg();
    for (int i = 0; i < kSectors; ++i) {
      const double dir = StalenessMap::centre_of(i);
      const Vec2 p = self_next + Vec2::polar(20.0, dir);
      const bool on = std::fabs(p.x) <= 52.5 + 5.0 && std::fabs(p.y) <= 34.0 + 5.0;
      const double ahead = std::max(0.0, std::cos(angle_diff_deg(dir, goal_dir) * kDeg2Rad));
      weight_[static_cast<std::size_t>(i)] = (!pitch_check_ || on) ? 1.0 + forward * ahead : 0.0;
    }
  }

  /// The face direction in [lo, hi] that keeps `dir` at least ball_margin inside the cone and
  /// covers the stalest sectors; when `dir` is out of reach, the reachable face nearest to it.
  double keep_in_view(double dir, double half, double lo, double hi) const {
    const double allowed = std::max(0.0, half - ball_margin_);
    const double rel = normalize_deg(dir - (lo + hi) * 0.5);
    const double target = (lo + hi) * 0.5 + rel;  // dir unwrapped next to the neck range
    double best = std::clamp(target, lo, hi), best_score = -1;
    for (double f = lo; f <= hi + 1e-9; f += view::kSectorDeg) {
      if (std::fabs(f - target) > allowed) continue;
      const double s = map_.score(f, half, weight_) - 1e-3 * std::fabs(f - target);
      if (s > best_score) { best_score = s; best = f; }
    }
    return normalize_deg(best);
  }

  double best_scan(double half, double lo, double hi) const {
    const double h = std::max(view::kSectorDeg, half - scan_shrink_);
    double best = (lo + hi) * 0.5, best_score = -1;
    for (double f = lo; f <= hi + 1e-9; f += view::kSectorDeg) {
      const double s = map_.score(f, h, weight_);
      if (s > best_score) { best_score = s; best = f; }
    }
    return normalize_deg(best);
  }

  double near_dist_;
  int stale_count_, lost_count_;
  bool track_fastest_;
  double narrow_dist_, wide_dist_, ball_margin_;
  bool follow_kick_;
  int kick_look_cycles_;
  double scan_shrink_;
  bool pitch_check_;
  bool kick_neck_, feel_ball_;
  double holder_forward_;
  view::ReceiverGuide guide_;

  StalenessMap map_;
  std::array<double, kSectors> weight_{};
  skills::InterceptTable table_;
  int last_time_ = -1;
  int last_stoppage_ = -1;
};

}  // namespace

FULLBACK_PLUGIN(view, "tactical", TacticalView)
