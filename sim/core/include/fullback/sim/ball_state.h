#pragma once
// The ball as the simulator stores it (global frame, metres per cycle).
#include <fullback/sdk/geom/vector2.h>

namespace fullback::sim {

struct Ball {
  Vec2 pos;
  Vec2 vel;
  Vec2 accel;               ///< summed kick/tackle accelerations, applied at the next step
  bool collided = false;    ///< touched a player in this step's collision pass
};

}  // namespace fullback::sim
