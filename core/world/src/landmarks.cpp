#include <fullback/world/landmarks.h>

#include <fullback/protocol/landmarks.h>

namespace fullback::world {

bool landmark_global_position(int id, Vec2& out) {
  const protocol::LandmarkLookup l = protocol::landmark_position(id);
  if (!l.valid) return false;
  out = l.pos;
  return true;
}

LineGeometry line_geometry(protocol::LineId id) {
  switch (id) {
    case protocol::LineId::Left: return {true, -52.5, 180.0};
    case protocol::LineId::Right: return {true, 52.5, 0.0};
    case protocol::LineId::Top: return {false, -34.0, -90.0};
    case protocol::LineId::Bottom: return {false, 34.0, 90.0};
  }
  return {};
}

}  // namespace fullback::world
