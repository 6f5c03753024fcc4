#include <fullback/agent/home_formation.h>

#include <algorithm>
#include <array>

namespace fullback::agent {
namespace {

// Index = unum - 1. Goalie, four defenders, four midfielders, two forwards.
constexpr std::array<Vec2, 11> kKickOff = {{
    {-50.0, 0.0}, {-36.0, -18.0}, {-38.0, -6.0}, {-38.0, 6.0}, {-36.0, 18.0},
    {-22.0, -20.0}, {-24.0, -7.0}, {-24.0, 7.0}, {-22.0, 20.0}, {-10.5, -3.0}, {-10.5, 3.0},
}};

constexpr std::array<Vec2, 11> kPlay = {{
    {-50.0, 0.0}, {-30.0, -18.0}, {-32.0, -6.0}, {-32.0, 6.0}, {-30.0, 18.0},
    {-10.0, -20.0}, {-12.0, -7.0}, {-12.0, 7.0}, {-10.0, 20.0}, {8.0, -6.0}, {8.0, 6.0},
}};

int index_of(int unum) { return std::clamp(unum, 1, 11) - 1; }

}  // namespace

Vec2 kick_off_position(int unum, bool our_kick_off) {
  const int i = index_of(unum);
  if (our_kick_off && i == 9) return {-0.7, 0.0};    // the kicker, the ball within its reach
  if (our_kick_off && i == 10) return {-4.0, 8.0};   // ready for the kick-off pass
  return kKickOff[i];
}

Vec2 play_position(int unum, Vec2 ball) {
  const int i = index_of(unum);
  const Vec2 base = kPlay[i];
  if (i == 0) return base;
  // Follow the ball: half of its x, a quarter of its y; the defence never goes past halfway.
  double x = base.x + ball.x * 0.5;
  double y = base.y + ball.y * 0.25;
  const double max_x = i <= 4 ? 0.0 : 45.0;
  x = std::clamp(x, -47.0, max_x);
  y = std::clamp(y, -31.0, 31.0);
  return {x, y};
}

}  // namespace fullback::agent
