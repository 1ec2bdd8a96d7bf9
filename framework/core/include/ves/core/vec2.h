#pragma once
#include <cmath>

namespace ves::core {

struct Vec2 {
  double x = 0, y = 0;

  constexpr Vec2 operator+(Vec2 o) const { return {x + o.x, y + o.y}; }
  constexpr Vec2 operator-(Vec2 o) const { return {x - o.x, y - o.y}; }
  constexpr Vec2 operator*(double k) const { return {x * k, y * k}; }
  constexpr Vec2 operator-() const { return {-x, -y}; }
  Vec2& operator+=(Vec2 o) { x += o.x; y += o.y; return *this; }
  constexpr double dot(Vec2 o) const { return x * o.x + y * o.y; }
  constexpr double cross(Vec2 o) const { return x * o.y - y * o.x; }
  double length() const { return std::sqrt(x * x + y * y); }  // hypot is slow, and overflow cannot happen here
  constexpr double lengthSquared() const { return x * x + y * y; }
  Vec2 normalized() const {
    double l = length();
    return l > 0 ? Vec2{x / l, y / l} : Vec2{};
  }
  Vec2 rotated(double radians) const {
    double c = std::cos(radians), s = std::sin(radians);
    return {c * x - s * y, s * x + c * y};
  }
  constexpr bool operator==(const Vec2&) const = default;
};

inline Vec2 fromAngle(double radians) { return {std::cos(radians), std::sin(radians)}; }

// Angle in [0, pi] between two non-zero vectors.
inline double angleBetween(Vec2 a, Vec2 b) {
  return std::atan2(std::fabs(a.cross(b)), a.dot(b));
}

}  // namespace ves::core
