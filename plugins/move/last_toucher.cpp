#include "last_toucher.h"

namespace fullback::formation {

void LastToucher::update(const WorldView& w) {
  if (w.is_our_set_play()) {
    side_ = w.our_side();
    return;
  }
  if (w.is_their_set_play()) {
    side_ = opposite(w.our_side());
    return;
  }
  if (!w.is_play_on() || !w.ball().pos_valid() || w.ball().pos_count > 1) return;
  // A little more than the kickable area: a touch may fall between two sights.
  constexpr double kSlack = 0.2;
  // Self is left out: the goalie's own touch neither makes nor clears a back pass.
  bool ours = false, theirs = false;
  for (const PlayerInfo& p : PlayerRange(w.state(), PlayerRange::Filter::All)) {
    if (p.pos_count > 1 || p.side == Side::Neutral) continue;
    if (!w.at_ball(p, kSlack)) continue;
    (p.side == w.our_side() ? ours : theirs) = true;
  }
  if (ours && theirs) side_ = Side::Neutral;
  else if (ours) side_ = w.our_side();
  else if (theirs) side_ = opposite(w.our_side());
}

}  // namespace fullback::formation
