#pragma once
// The 55 compiled-in landmarks in the order see messages list them (docs/protocol.md §6.1.2).
#include <array>
#include <string_view>

#include <fullback/sdk/geom/vector2.h>

namespace fullback::sim::server {

struct Landmark {
  std::string_view name;  ///< "(f c)", "(g r)", ...
  Vec2 pos;
  bool goal = false;
};

const std::array<Landmark, 55>& landmarks();

}  // namespace fullback::sim::server
