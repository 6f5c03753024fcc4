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
    // Keep a running player running only while its velocity is fresh; long-unseen players
    // are assumed to slow down rather than run in a straight line forever.
    const double k = t.vel_count <= m.persist_cycles ? m.persistence : 0.0;
    t.filter.predict(m.decay, m.rand, m.accel_sigma, k);
    t.filter.clamp_speed(m.max_speed);
    auto inc = [](int& c) { if (c < kNeverSeen) ++c; };
    inc(t.pos_count);
    inc(t.vel_count);
    inc(t.body_count);
    inc(t.face_count);
    inc(t.point_count);
    inc(t.unum_count);
    if (t.unum > 0 && t.unum_count > identity_memory_) {
      t.unum = 0;
      t.goalie = false;
    }
    t.kicking = false;
    if (t.pos_count > 2) t.tackling = false;
    const int limit = (t.unum > 0 && t.team != TeamTag::Unknown) ? kForgetIdentified : kForgetUnidentified;
    if (t.pos_count > limit) t.active = false;
  }
}

bool PlayerTracker::compatible(const TrackedPlayer& t, const PlayerSighting& s) {
  if (s.team != TeamTag::Unknown && t.team != TeamTag::Unknown && t.team != s.team) return false;
  if (s.unum > 0 && t.unum > 0 && t.unum != s.unum) return false;
  // A fully identified memory only takes a sighting with the same id or an anonymous one.
  if (s.team != TeamTag::Unknown && s.unum > 0 && t.unum > 0) return false;
  return true;
}

double PlayerTracker::match_radius(const TrackedPlayer& t, const PlayerSighting& s) const {
  return radius_base_ + 2.0 * s.dist_halfwidth + radius_per_cycle_ * std::min(t.pos_count, radius_cycles_cap_);
}

void PlayerTracker::apply(TrackedPlayer& t, const PlayerSighting& s, const PlayerMotion& m) {
  if (t.team == TeamTag::Unknown) t.team = s.team;
  if (t.unum == 0) t.unum = s.unum;
  if (s.unum > 0) t.unum_count = 0;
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
  count = std::min(count, kMaxSightings);
  std::array<bool, kMaxSightings> done{};
  for (int level = 0; level < 3; ++level) {
    // Exact identities first: they need no distance test.
    if (level == 0) {
      for (int k = 0; k < count; ++k) {
        const PlayerSighting& s = sightings[k];
        if (info_level(s) != 0) continue;
        for (TrackedPlayer& t : tracks_) {
          if (t.active && !t.matched && t.team == s.team && t.unum == s.unum) {
            apply(t, s, m);
            done[static_cast<std::size_t>(k)] = true;
            break;
          }
        }
      }
    }
    // Then every compatible (sighting, memory) pair within its radius, nearest (relative to
    // the radius) first, so one far-off sighting cannot take a memory another one fits better.
    int n = 0;
    for (int k = 0; k < count; ++k) {
      const PlayerSighting& s = sightings[k];
      if (done[static_cast<std::size_t>(k)] || info_level(s) != level) continue;
      const Vec2 z = sighting_position(s.polar);
      for (int i = 0; i < kCapacity; ++i) {
        const TrackedPlayer& t = tracks_[static_cast<std::size_t>(i)];
        if (!t.active || t.matched || !compatible(t, s)) continue;
        const double r = match_radius(t, s);
        const double d = t.filter.pos().dist(z);
        if (d < r && n < static_cast<int>(pairs_.size())) pairs_[static_cast<std::size_t>(n++)] = {d / r, k, i};
      }
    }
    std::sort(pairs_.begin(), pairs_.begin() + n, [](const Pair& a, const Pair& b) { return a.cost < b.cost; });
    for (int p = 0; p < n; ++p) {
      const Pair& pr = pairs_[static_cast<std::size_t>(p)];
      TrackedPlayer& t = tracks_[static_cast<std::size_t>(pr.track)];
      if (done[static_cast<std::size_t>(pr.sighting)] || t.matched) continue;
      apply(t, sightings[pr.sighting], m);
      done[static_cast<std::size_t>(pr.sighting)] = true;
    }
    // Unmatched sightings of this level become new memories: a free slot, else the stalest.
    for (int k = 0; k < count; ++k) {
      const PlayerSighting& s = sightings[k];
      if (done[static_cast<std::size_t>(k)] || info_level(s) != level) continue;
      int worst = -1, worst_count = -1;
      for (int i = 0; i < kCapacity; ++i) {
        const TrackedPlayer& t = tracks_[static_cast<std::size_t>(i)];
        if (!t.active) { worst = i; break; }
        if (!t.matched && t.pos_count > worst_count) { worst_count = t.pos_count; worst = i; }
      }
      if (worst < 0) continue;
      TrackedPlayer& t = tracks_[static_cast<std::size_t>(worst)];
      t = TrackedPlayer{};
      t.active = true;
      apply(t, s, m);
      done[static_cast<std::size_t>(k)] = true;
    }
  }
}

void PlayerTracker::hear(TeamTag team, int unum, Vec2 pos, double pos_var, int count) {
  if (team == TeamTag::Unknown || unum < 1 || unum > 11) return;
  TrackedPlayer* target = nullptr;
  for (TrackedPlayer& t : tracks_) {
    if (t.active && t.team == team && t.unum == unum) { target = &t; break; }
  }
  if (!target) {
    // An anonymous (or team-only) memory where the report puts the player takes its identity.
    double best = 0;
    for (TrackedPlayer& t : tracks_) {
      if (!t.active || t.unum > 0 || (t.team != TeamTag::Unknown && t.team != team)) continue;
      const double r = radius_base_ + radius_per_cycle_ * std::min(t.pos_count, radius_cycles_cap_);
      const double d = t.filter.pos().dist(pos) / r;
      if (d < 1.0 && (!target || d < best)) { target = &t; best = d; }
    }
  }
  if (target) {
    if (target->pos_count <= count) return;
    target->team = team;
    target->unum = unum;
    target->unum_count = std::min(target->unum_count, count);
    target->filter.update_cartesian(pos, pos_var, {}, 0.0);
    target->pos_count = count;
    target->unseen_in_view = 0;
    return;
  }
  int slot = -1, stalest = count;
  for (int i = 0; i < kCapacity; ++i) {
    const TrackedPlayer& t = tracks_[static_cast<std::size_t>(i)];
    if (!t.active) { slot = i; break; }
    if (t.pos_count > stalest) { stalest = t.pos_count; slot = i; }
  }
  if (slot < 0) return;
  TrackedPlayer& t = tracks_[static_cast<std::size_t>(slot)];
  t = TrackedPlayer{};
  t.active = true;
  t.team = team;
  t.unum = unum;
  t.unum_count = count;
  t.filter.reset(pos, pos_var, {}, 0.25);
  t.pos_count = count;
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
