#pragma once
// Global positions of the 55 landmarks (53 flags + 2 goals) by the ids SeenLandmark uses
// (docs/protocol.md §6.1.2, the server's compiled-in defaults), and of the four field lines.
#include <array>
#include <string_view>

#include <fullback/protocol/messages.h>
#include <fullback/sdk/geom/vector2.h>

namespace fullback::protocol {

struct Landmark {
  std::string_view name;  ///< as in a see message, e.g. "f c t", "g r"
  Vec2 pos;               ///< global coordinates
  bool goal = false;
};

inline constexpr std::array<Landmark, kLandmarkCount> kLandmarks{{
    {"f c", {0, 0}},           {"f c t", {0, -34}},       {"f c b", {0, 34}},
    {"f r t", {52.5, -34}},    {"f r b", {52.5, 34}},     {"f l t", {-52.5, -34}},
    {"f l b", {-52.5, 34}},    {"f g r b", {52.5, 7.01}}, {"g r", {52.5, 0}, true},
    {"f g r t", {52.5, -7.01}}, {"f g l b", {-52.5, 7.01}}, {"g l", {-52.5, 0}, true},
    {"f g l t", {-52.5, -7.01}}, {"f p r b", {36, 20.16}}, {"f p r c", {36, 0}},
    {"f p r t", {36, -20.16}}, {"f p l b", {-36, 20.16}}, {"f p l c", {-36, 0}},
    {"f p l t", {-36, -20.16}}, {"f t 0", {0, -39}},
    {"f t r 10", {10, -39}},   {"f t r 20", {20, -39}},   {"f t r 30", {30, -39}},
    {"f t r 40", {40, -39}},   {"f t r 50", {50, -39}},
    {"f t l 10", {-10, -39}},  {"f t l 20", {-20, -39}},  {"f t l 30", {-30, -39}},
    {"f t l 40", {-40, -39}},  {"f t l 50", {-50, -39}},
    {"f b 0", {0, 39}},
    {"f b r 10", {10, 39}},    {"f b r 20", {20, 39}},    {"f b r 30", {30, 39}},
    {"f b r 40", {40, 39}},    {"f b r 50", {50, 39}},
    {"f b l 10", {-10, 39}},   {"f b l 20", {-20, 39}},   {"f b l 30", {-30, 39}},
    {"f b l 40", {-40, 39}},   {"f b l 50", {-50, 39}},
    {"f r 0", {57.5, 0}},
    {"f r t 10", {57.5, -10}}, {"f r t 20", {57.5, -20}}, {"f r t 30", {57.5, -30}},
    {"f r b 10", {57.5, 10}},  {"f r b 20", {57.5, 20}},  {"f r b 30", {57.5, 30}},
    {"f l 0", {-57.5, 0}},
    {"f l t 10", {-57.5, -10}}, {"f l t 20", {-57.5, -20}}, {"f l t 30", {-57.5, -30}},
    {"f l b 10", {-57.5, 10}},  {"f l b 20", {-57.5, 20}},  {"f l b 30", {-57.5, 30}},
}};

inline constexpr int kLandmarkGoalRight = 8;
inline constexpr int kLandmarkGoalLeft = 11;

/// Position of a landmark id; ids out of range give valid == false.
struct LandmarkLookup { Vec2 pos; bool valid = false; };
constexpr LandmarkLookup landmark_position(int id) {
  if (id < 0 || id >= kLandmarkCount) return {};
  return {kLandmarks[static_cast<std::size_t>(id)].pos, true};
}

/// The field lines: x = -52.5 (left), x = 52.5 (right), y = -34 (top), y = 34 (bottom).
struct FieldLine { LineId id; bool vertical; double coord; };
inline constexpr std::array<FieldLine, 4> kFieldLines{{
    {LineId::Left, true, -52.5}, {LineId::Right, true, 52.5},
    {LineId::Top, false, -34.0}, {LineId::Bottom, false, 34.0},
}};

}  // namespace fullback::protocol
