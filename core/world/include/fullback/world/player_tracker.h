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
};

class PlayerTracker {
 public:
  static constexpr int kCapacity = 32;

  void clear();
  /// One server step: predict every remembered player and age its counts; forget old ones.
  void age(const PlayerMotion& motion);
  /// Matches and applies the sightings of one see. `count` sightings in `sightings`.
  void observe(const PlayerSighting* sightings, int count, const PlayerMotion& motion);
  /// Removes remembered players that lie well inside the view cone (or within the close
  /// distance) but were not seen in this see.
  void remove_ghosts(Vec2 self_pos, double face, double view_angle, double visible_distance);
  /// Writes up to kMaxPlayers players into the state (most recently seen first by slot order).
  void export_to(WorldState& ws, Side our_side, const std::array<int, 12>& our_types,
                 const std::array<int, 12>& their_types) const;

  const std::array<TrackedPlayer, kCapacity>& tracks() const { return tracks_; }

 private:
  int find_match(const PlayerSighting& s) const;
  void apply(TrackedPlayer& t, const PlayerSighting& s, const PlayerMotion& motion);
  std::array<TrackedPlayer, kCapacity> tracks_{};
};

}  // namespace fullback::world
