#pragma once
// Landmark positions (from the protocol table) and the pitch lines with their outward normals.
#include <fullback/protocol/messages.h>
#include <fullback/sdk/geom/vector2.h>

namespace fullback::world {

/// Global (unmirrored) position of landmark `id` (0 = (f c) ... 54 = (f l b 30)).
/// Returns false for ids outside [0, kLandmarkCount).
bool landmark_global_position(int id, Vec2& out);

/// A pitch line in the global frame: the coordinate it lies on and the direction of the
/// normal pointing from the inside of the pitch to the line (degrees).
struct LineGeometry {
  bool vertical = true;   ///< x = value (left/right) or y = value (top/bottom)
  double value = 0;
  double outward_normal_deg = 0;
};
LineGeometry line_geometry(protocol::LineId id);

}  // namespace fullback::world
