#pragma once
// Memory of the other 21 players: sightings are matched to remembered players (exact id
// first, then the nearest identity-compatible candidate within a count-dependent radius),
// each remembered player is a constant-velocity Kalman filter, counts age every cycle,
// long-unseen players are forgotten and players that should be in the view cone but are not
// seen are removed as ghosts. Fixed capacity: no allocation.
#include <array>

#include <fullback/sdk/world_state.h>
#include <fullback/world/object_filter.h>

namespace fullback::world {

/// Which team a sighting or memory belongs to, in own-team terms.
enum class TeamTag : std::uint8_t { Unknown, Ours, Theirs };

struct PlayerSighting {
  TeamTag team = TeamTag::Unknown;
  int unum = 0;
  bool goalie = false;
  PolarSighting polar;
  double dist_halfwidth = 0;  ///< half width of the distance interval (for the match radius)
  bool has_body = false;
  double body = 0;            ///< global, own-team frame
  double face = 0;
  bool pointing = false;
  double point_dir = 0;       ///< global
  bool tackling = false;
  bool kicking = false;
};

struct TrackedPlayer {
  bool active = false;
  TeamTag team = TeamTag::Unknown;
  int unum = 0;
  bool goalie = false;
  ObjectFilter filter;
  double body = 0, face = 0, point_dir = 0;
  int pos_count = kNeverSeen, vel_count = kNeverSeen, body_count = kNeverSeen, face_count = kNeverSeen;
  int point_count = kNeverSeen;
  int unum_count = kNeverSeen;  ///< cycles since a sighting with this number confirmed it
  int unseen_in_view = 0;     ///< consecutive sees in which it should have been seen
  bool tackling = false, kicking = false, pointing = false;
  bool matched = false;       ///< matched in the current see
};

/// Motion constants used for every other player (their types are mostly unknown).
struct PlayerMotion {
  double decay = 0.4;
  double rand = 0.1;
  double accel_sigma = 0.25;  ///< unknown dashes, per axis, m/cycle
  double max_speed = 0.5;     ///< after decay (reported velocity), m/cycle
  double persistence = 1.0;   ///< players keep dashing (see ObjectFilter::predict)...
  int persist_cycles = 2;     ///< ... for this many cycles after a velocity sighting
};

class PlayerTracker {
 public:
  static constexpr int kCapacity = 32;
  static constexpr int kMaxSightings = 32;

  /// Match radius: base + 2 * distance half-width + per_cycle * min(pos_count, cap).
  void set_match_radius(double base, double per_cycle, int cycles_cap) {
    radius_base_ = base;
    radius_per_cycle_ = per_cycle;
    radius_cycles_cap_ = cycles_cap;
  }
  /// A number not confirmed by a numbered sighting for this many cycles is dropped: far
  /// players are seen without numbers, and proximity matching may have swapped them.
  void set_identity_memory(int cycles) { identity_memory_ = cycles; }

  void clear();
  /// One server step: predict every remembered player and age its counts; forget old ones.
  void age(const PlayerMotion& motion);
  /// Matches and applies the sightings of one see. `count` sightings in `sightings`.
  void observe(const PlayerSighting* sightings, int count, const PlayerMotion& motion);
  /// A teammate's report of a player (team, number, position with per-axis variance, `count`
  /// cycles old): updates that player's memory when the report is fresher than it, claims an
  /// anonymous memory nearby, or starts a new one. Our own fresher sightings win.
  void hear(TeamTag team, int unum, Vec2 pos, double pos_var, int count);
  /// Removes remembered players that lie well inside the view cone (or within the close
  /// distance) but were not seen in this see.
  void remove_ghosts(Vec2 self_pos, double face, double view_angle, double visible_distance);
  /// Writes up to kMaxPlayers players into the state (most recently seen first by slot order).
  void export_to(WorldState& ws, Side our_side, const std::array<int, 12>& our_types,
                 const std::array<int, 12>& their_types) const;

  const std::array<TrackedPlayer, kCapacity>& tracks() const { return tracks_; }

 private:
  struct Pair { double cost; int sighting; int track; };
  static bool compatible(const TrackedPlayer& t, const PlayerSighting& s);
  double match_radius(const TrackedPlayer& t, const PlayerSighting& s) const;
  void apply(TrackedPlayer& t, const PlayerSighting& s, const PlayerMotion& motion);
  std::array<TrackedPlayer, kCapacity> tracks_{};
  std::array<Pair, kCapacity * kMaxSightings> pairs_{};  // scratch for observe()
  double radius_base_ = 1.5;
  double radius_per_cycle_ = 0.6;
  int radius_cycles_cap_ = 15;
  int identity_memory_ = 40;  // cycles an unconfirmed number is kept
};

}  // namespace fullback::world
