#pragma once
// The built-in team shape: a 4-4-2 in the own-team frame (we attack +x), by uniform number.
#include <fullback/sdk/geom/vector2.h>

namespace fullback::agent {

/// Where uniform number `unum` stands for a kick-off; `our_kick_off` puts a striker at the ball.
/// Every position is in our half and, for their kick-off, outside the centre circle.
Vec2 kick_off_position(int unum, bool our_kick_off);

/// The position to hold in play: the 4-4-2 base shifted towards the ball, inside the pitch.
Vec2 play_position(int unum, Vec2 ball);

}  // namespace fullback::agent
