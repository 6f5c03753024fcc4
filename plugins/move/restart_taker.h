#pragma once
// Who kicked our last restart, while that player may not touch the ball again. After a set-play
// kick, the taker touching the ball again after a dash, before any other player has, is a
// free_kick_fault (the ball goes to them). Every player keeps this itself: the taker is the one
// of us nearest to the ball in our set play when play turns on; it is forgotten once another
// player has been within reach of the ball, when play stops, or after `memory` cycles.
// Our goal kick stays a set play until the ball leaves the penalty area: there the taker is
// barred from the kick on (the ball moved off its spot) until another player has been at it.
#include <fullback/sdk/world_view.h>

namespace fullback::formation {

class RestartTaker {
 public:
  explicit RestartTaker(int memory = 50) : memory_(memory) {}

  /// Call once per decision (the move slot is not called while kickable, which is fine: the
  /// kick happens between the last set-play call and the first play-on call).
  void update(const WorldView& w);

  /// Shirt number of the taker (self included), 0 when none is barred from the ball.
  int taker() const { return taker_; }
  bool self_is_taker(const WorldView& w) const { return taker_ != 0 && taker_ == w.self().unum; }
  /// True for the teammate (not self) that is the barred taker.
  bool is_taker(const PlayerInfo& mate, const WorldView& w) const {
    return taker_ != 0 && mate.side == w.our_side() && mate.unum == taker_;
  }

 private:
  bool someone_else_at_ball(const WorldView& w) const;

  int memory_;
  PlayMode last_mode_ = PlayMode::BeforeKickOff;
  int nearest_ = 0;  ///< of us nearest to the ball in our set play (0: unknown)
  Vec2 spot_;        ///< the ball when our set play began
  bool kicked_ = false;  ///< our goal kick has been kicked (the ball left its spot)
  int taker_ = 0;
  int since_ = 0;
};

}  // namespace fullback::formation
