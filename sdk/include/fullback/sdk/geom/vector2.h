#pragma once
// 2-D vector in the server's global frame (metres; +x to the right goal, +y downwards).
#include <cmath>

namespace fullback {

struct Vec2 {
  double x = 0.0;
  double y = 0.0;

  constexpr Vec2() = default;
  constexpr Vec2(double x_, double y_) : x(x_), y(y_) {}

  /// Vector of length r at direction deg (degrees, 0 = +x, +90 = +y).
  static Vec2 polar(double r, double deg) {
    const double a = deg * (M_PI / 180.0);
    return {r * std::cos(a), r * std::sin(a)};
  }

  constexpr Vec2 operator+(Vec2 o) const { return {x + o.x, y + o.y}; }
  constexpr Vec2 operator-(Vec2 o) const { return {x - o.x, y - o.y}; }
  constexpr Vec2 operator-() const { return {-x, -y}; }
  constexpr Vec2 operator*(double s) const { return {x * s, y * s}; }
  constexpr Vec2 operator/(double s) const { return {x / s, y / s}; }
  constexpr Vec2& operator+=(Vec2 o) { x += o.x; y += o.y; return *this; }
  constexpr Vec2& operator-=(Vec2 o) { x -= o.x; y -= o.y; return *this; }
  constexpr Vec2& operator*=(double s) { x *= s; y *= s; return *this; }
  constexpr bool operator==(const Vec2&) const = default;

  // sqrt(x² + y²) as rcssserver and librcsc compute it (hypot is slower and rounds differently).
  double length() const { return std::sqrt(x * x + y * y); }
  constexpr double length2() const { return x * x + y * y; }
  double dist(Vec2 o) const { return (*this - o).length(); }
  constexpr double dist2(Vec2 o) const { return (*this - o).length2(); }
  /// Direction in degrees in [-180, 180]; 0 for the zero vector (as rcssserver).
  double dir_deg() const { return (x == 0.0 && y == 0.0) ? 0.0 : std::atan2(y, x) * (180.0 / M_PI); }
  constexpr double dot(Vec2 o) const { return x * o.x + y * o.y; }
  constexpr double cross(Vec2 o) const { return x * o.y - y * o.x; }
  Vec2 normalized() const { const double l = length(); return l > 0 ? *this / l : Vec2{}; }
  Vec2 with_length(double len) const { return normalized() * len; }
  Vec2 rotated_deg(double deg) const {
    const double a = deg * (M_PI / 180.0), c = std::cos(a), s = std::sin(a);
    return {x * c - y * s, x * s + y * c};
  }
};

constexpr Vec2 operator*(double s, Vec2 v) { return v * s; }

}  // namespace fullback
