#include <fullback/world/player_tracker.h>

#include <algorithm>
#include <cmath>

#include <fullback/sdk/geom/angle.h>

namespace fullback::world {
namespace {

constexpr int kForgetIdentified = 100;  // cycles
constexpr int kForgetUnidentified = 30;

int info_level(const PlayerSighting& s) {
  if (s.team != TeamTag::Unknown && s.unum > 0) return 0;
  if (s.team != TeamTag::Unknown) return 1;
  return 2;
}

}  // namespace

void PlayerTracker::clear() { tracks_ = {}; }

void PlayerTracker::age(const PlayerMotion& m) {
  for (TrackedPlayer& t : tracks_) {
    if (!t.active) continue;
    t.filter.predict(m.decay, m.rand, m.accel_sigma);
    t.filter.clamp_speed(m.max_speed);
    auto inc = [](int& c) { if (c < kNeverSeen) ++c; };
    inc(t.pos_count);
    inc(t.vel_count);
    inc(t.body_count);
    inc(t.face_count);
    inc(t.point_count);
    t.kicking = false;
    if (t.pos_count > 2) t.tackling = false;
    const int limit = (t.unum > 0 && t.team != TeamTag::Unknown) ? kForgetIdentified : kForgetUnidentified;
    if (t.pos_count > limit) t.active = false;
  }
}

int PlayerTracker::find_match(const PlayerSighting& s) const {
  const Vec2 z = sighting_position(s.polar);
  // Exact identity first.
  if (s.team != TeamTag::Unknown && s.unum > 0) {
    for (int i = 0; i < kCapacity; ++i) {
      const TrackedPlayer& t = tracks_[static_cast<std::size_t>(i)];
      if (t.active && !t.matched && t.team == s.team && t.unum == s.unum) return i;
    }
  }
  int best = -1;
  double best_d = 1e18;
  for (int i = 0; i < kCapacity; ++i) {
    const TrackedPlayer& t = tracks_[static_cast<std::size_t>(i)];
    if (!t.active || t.matched) continue;
    if (s.team != TeamTag::Unknown && t.team != TeamTag::Unknown && t.team != s.team) continue;
    if (s.unum > 0 && t.unum > 0 && t.unum != s.unum) continue;
    // A fully identified memory only takes a sighting with the same id or an anonymous one.
    if (s.team != TeamTag::Unknown && s.unum > 0 && t.unum > 0) continue;
    const double d = t.filter.pos().dist(z);
    const double radius = 1.5 + 2.0 * s.dist_halfwidth + 1.0 * std::min(t.pos_count, 25);
    if (d < radius && d < best_d) {
      best_d = d;
      best = i;
    }
  }
  return best;
}

void PlayerTracker::apply(TrackedPlayer& t, const PlayerSighting& s, const PlayerMotion& m) {
  if (t.team == TeamTag::Unknown) t.team = s.team;
  if (t.unum == 0) t.unum = s.unum;
  if (s.goalie) t.goalie = true;
  const bool fresh = !t.filter.initialized() || t.pos_count >= kNeverSeen;
  if (fresh) {
    t.filter = ObjectFilter{};
  }
  t.filter.update(s.polar);
  t.filter.clamp_speed(m.max_speed * 1.5);
  t.pos_count = 0;
  if (s.polar.has_change) t.vel_count = 0;
  else if (t.vel_count > 2 && t.filter.vel_var() < 0.05) t.vel_count = 2;
  if (s.has_body) {
    t.body = s.body;
    t.face = s.face;
    t.body_count = 0;
    t.face_count = 0;
  }
  t.pointing = s.pointing;
  if (s.pointing) {
    t.point_dir = s.point_dir;
    t.point_count = 0;
  }
  t.tackling = s.tackling;
  t.kicking = s.kicking;
  t.unseen_in_view = 0;
  t.matched = true;
}

void PlayerTracker::observe(const PlayerSighting* sightings, int count, const PlayerMotion& m) {
  for (TrackedPlayer& t : tracks_) t.matched = false;
  for (int level = 0; level < 3; ++level) {
    for (int k = 0; k < count; ++k) {
      const PlayerSighting& s = sightings[k];
      if (info_level(s) != level) continue;
      int idx = find_match(s);
      if (idx < 0) {
        // New memory: a free slot, else the stalest unmatched one.
        int worst = -1, worst_count = -1;
        for (int i = 0; i < kCapacity; ++i) {
          const TrackedPlayer& t = tracks_[static_cast<std::size_t>(i)];
          if (!t.active) { worst = i; break; }
          if (!t.matched && t.pos_count > worst_count) { worst_count = t.pos_count; worst = i; }
        }
        if (worst < 0) continue;
        tracks_[static_cast<std::size_t>(worst)] = TrackedPlayer{};
        tracks_[static_cast<std::size_t>(worst)].active = true;
        idx = worst;
      }
      apply(tracks_[static_cast<std::size_t>(idx)], s, m);
    }
  }
  // A fully identified sighting may have made an older anonymous duplicate of it redundant;
  // such duplicates are removed by the ghost check when they should be visible.
}

void PlayerTracker::remove_ghosts(Vec2 self_pos, double face, double view_angle, double visible_distance) {
  for (TrackedPlayer& t : tracks_) {
    if (!t.active || t.matched) continue;
    const Vec2 rel = t.filter.pos() - self_pos;
    const double d = rel.length();
    const double uncertainty = 0.5 + 2.0 * std::sqrt(t.filter.pos_var());
    bool should_see = false;
    if (d + uncertainty < visible_distance) should_see = true;
    if (d > uncertainty + 0.5) {
      const double margin = std::atan2(uncertainty, d) * kRad2Deg + 1.0;
      if (angle_diff_deg(rel.dir_deg(), face) + margin < 0.5 * view_angle) should_see = true;
    }
    if (should_see && ++t.unseen_in_view >= 1) t.active = false;
  }
}

void PlayerTracker::export_to(WorldState& ws, Side our_side, const std::array<int, 12>& our_types,
                              const std::array<int, 12>& their_types) const {
  int n = 0;
  // Identified players first, then the others, each in slot order.
  for (int pass = 0; pass < 2; ++pass) {
    for (const TrackedPlayer& t : tracks_) {
      if (!t.active || n >= kMaxPlayers) continue;
      const bool identified = t.team != TeamTag::Unknown && t.unum > 0;
      if ((pass == 0) != identified) continue;
      PlayerInfo& p = ws.players[static_cast<std::size_t>(n++)];
      p = PlayerInfo{};
      p.side = t.team == TeamTag::Ours ? our_side : t.team == TeamTag::Theirs ? opposite(our_side) : Side::Neutral;
      p.unum = t.unum;
      p.goalie = t.goalie;
      if (t.unum >= 1 && t.unum <= 11) {
        if (t.team == TeamTag::Ours) p.type_id = our_types[static_cast<std::size_t>(t.unum)];
        else if (t.team == TeamTag::Theirs) p.type_id = their_types[static_cast<std::size_t>(t.unum)];
      }
      p.pos = t.filter.pos();
      p.vel = t.filter.vel();
      p.body = t.body;
      p.face = t.face;
      p.pos_count = t.pos_count;
      p.vel_count = t.vel_count;
      p.body_count = t.body_count;
      p.face_count = t.face_count;
      p.tackling = t.tackling;
      p.kicking = t.kicking;
      p.pointing = t.pointing;
      p.point_dir = t.point_dir;
      p.point_count = t.point_count;
    }
  }
  ws.player_count = n;
}

}  // namespace fullback::world
