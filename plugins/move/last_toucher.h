#pragma once
// Which side touched the ball last, as far as this player saw: the goalie may not catch a ball a
// teammate kicked last (back_pass: their indirect free kick in our goal area's corner). A
// player other than self seen within kickable reach of the ball counts as touching it (the
// goalie's own touch changes nothing in the rule); both sides there at once
// leave it open (the server's rule cancels the back pass then). Set plays give it to the side
// taking them.
#include <fullback/sdk/world_view.h>

namespace fullback::formation {

class LastToucher {
 public:
  /// Call once per decision.
  void update(const WorldView& w);
  /// Side::Neutral when not known.
  Side side() const { return side_; }
  bool ours(const WorldView& w) const { return side_ == w.our_side(); }

 private:
  Side side_ = Side::Neutral;
};

}  // namespace fullback::formation
