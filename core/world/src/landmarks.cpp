#include <fullback/world/landmarks.h>

#include <array>

namespace fullback::world {
namespace {

// Table order as the server sends them (protocol.md §6.1.2).
constexpr std::array<Vec2, protocol::kLandmarkCount> kLandmarks{{
    {0, 0}, {0, -34}, {0, 34}, {52.5, -34}, {52.5, 34}, {-52.5, -34}, {-52.5, 34},
    {52.5, 7.01}, {52.5, 0}, {52.5, -7.01}, {-52.5, 7.01}, {-52.5, 0}, {-52.5, -7.01},
    {36, 20.16}, {36, 0}, {36, -20.16}, {-36, 20.16}, {-36, 0}, {-36, -20.16},
    {0, -39}, {10, -39}, {20, -39}, {30, -39}, {40, -39}, {50, -39},
    {-10, -39}, {-20, -39}, {-30, -39}, {-40, -39}, {-50, -39},
    {0, 39}, {10, 39}, {20, 39}, {30, 39}, {40, 39}, {50, 39},
    {-10, 39}, {-20, 39}, {-30, 39}, {-40, 39}, {-50, 39},
    {57.5, 0}, {57.5, -10}, {57.5, -20}, {57.5, -30}, {57.5, 10}, {57.5, 20}, {57.5, 30},
    {-57.5, 0}, {-57.5, -10}, {-57.5, -20}, {-57.5, -30}, {-57.5, 10}, {-57.5, 20}, {-57.5, 30},
}};

}  // namespace

bool landmark_global_position(int id, Vec2& out) {
  if (id < 0 || id >= protocol::kLandmarkCount) return false;
  out = kLandmarks[static_cast<std::size_t>(id)];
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
