#pragma once
// Value types of the chain search: the per-cycle scene (what does not change while searching),
// the predicted state a node holds, and one action of a chain. All fixed-size: a node is copied
// by value into a preallocated pool, nothing is allocated while searching.
#include <array>
#include <cstdint>

#include <fullback/sdk/geom/vector2.h>
#include <fullback/sdk/kick_decision.h>
#include <fullback/sdk/world_state.h>

namespace fullback::kick_chain {

inline constexpr int kMaxMates = 11;       ///< self (index 0) and up to 10 teammates
inline constexpr int kMaxOpps = 22;        ///< opponents, plus unknown players treated as opponents
inline constexpr int kMaxSteps = 60;       ///< look-ahead of every trajectory
inline constexpr int kMaxSceneTypes = kMaxPlayerTypes;

enum class ActionKind : std::uint8_t { Hold, Dribble, DirectPass, LeadPass, ThroughPass, Cross, Shoot };
const char* action_kind_name(ActionKind k);  ///< "hold", "dribble", "direct pass", ...
KickDescription kick_description(ActionKind k);  ///< the typed label of an action kind
inline bool is_pass(ActionKind k) {
  return k == ActionKind::DirectPass || k == ActionKind::LeadPass || k == ActionKind::ThroughPass || k == ActionKind::Cross;
}

/// One action of a chain, as a generator proposes it.
struct ChainAction {
  ActionKind kind = ActionKind::Hold;
  std::int8_t from = 0;   ///< holder (mate index)
  std::int8_t to = 0;     ///< next holder (mate index; == from for hold, dribble, shoot)
  Vec2 target;            ///< where the ball goes (the receiver meets it there)
  double first_speed = 0; ///< ball speed after the (last) kick, m/cycle
  double first_dir = 0;   ///< global direction of the ball from its start, degrees
  int kicks = 1;          ///< kicks before the ball leaves (smart kick), 0 for hold
  int steps = 1;          ///< cycles until the next holder controls the ball
  double success = 1;     ///< estimated probability the action works, (0, 1]
  bool final = false;     ///< nothing follows (shoot)
};

/// What a node knows of the predicted future: ball, holder and everyone's positions.
struct PredictState {
  Vec2 ball;
  int holder = 0;          ///< mate index; 0 is self
  int time = 0;            ///< cycles since now
  double offside_x = 0;    ///< their second-last defender's x (or the ball's, if ahead)
  std::array<Vec2, kMaxMates> mates{};
  std::array<Vec2, kMaxOpps> opps{};
};

/// Per-cycle constants: who is who, their types and what they can reach in k steps.
struct Scene {
  int mate_count = 0;              ///< including self
  int opp_count = 0;
  std::array<int, kMaxMates> mate_unum{};
  std::array<int, kMaxMates> mate_type{};  ///< index into reach / kickable
  std::array<bool, kMaxMates> mate_usable{};  ///< seen recently enough to pass to
  std::array<int, kMaxOpps> opp_type{};
  std::array<bool, kMaxOpps> opp_goalie{};
  std::array<int, kMaxOpps> opp_pos_count{};       ///< cycles since each was seen
  std::array<double, kMaxOpps> opp_stale_bonus{};  ///< extra reach of opponents not seen lately
  /// reach[t][k]: metres a player of scene type t covers from rest in k cycles of full dashes.
  std::array<std::array<double, kMaxSteps + 1>, kMaxSceneTypes> reach{};
  std::array<double, kMaxSceneTypes> kickable{};
  std::array<double, kMaxSceneTypes> catch_dist{};
  std::array<double, kMaxSceneTypes> dash_speed{};  ///< terminal full-dash speed
  int type_count = 0;
  // Ball physics.
  double ball_decay = 0.94;
  double ball_speed_max = 3.0;
  double goal_half_width = 7.01;
  // The real kick at the root: what one kick can give in a direction.
  Vec2 root_ball;              ///< where the first action starts
  Vec2 root_ball_vel;
  double root_max_accel = 0;   ///< largest acceleration of one kick from the real ball position
  /// The holder takes our restart (or continues its kicks): kicking the ball again after a dash
  /// is a free-kick fault, so the first action must send the ball away (no dribble, no hold).
  bool restart = false;
  const WorldState* world = nullptr;  ///< the real state (root execution only; never read in the search)
};

}  // namespace fullback::kick_chain
