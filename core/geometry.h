// SPDX-License-Identifier: MIT
// Small value types of the world frame (x right, y up, SI units, angles counter-clockwise).
#pragma once

#include <cmath>

namespace gs {

struct Vec2 {
  double x = 0.0, y = 0.0;
};
inline Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
inline Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
inline Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
inline double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
/// z-component of the 2-D cross product a x b (counter-clockwise positive).
inline double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
inline double norm(Vec2 a) { return std::hypot(a.x, a.y); }
/// Unit vector at angle a (rad) from +x.
inline Vec2 dir(double a) { return {std::cos(a), std::sin(a)}; }
/// a rotated by +90 degrees.
inline Vec2 perp(Vec2 a) { return {-a.y, a.x}; }

/// A planar pose: position (m) and the major-axis angle from +x (rad, unwrapped).
struct Pose {
  double x_m = 0.0, y_m = 0.0, theta_rad = 0.0;
  Vec2 position() const { return {x_m, y_m}; }
};

inline constexpr double kPi = 3.14159265358979323846;
inline double deg(double rad) { return rad * 180.0 / kPi; }
inline double rad(double deg) { return deg * kPi / 180.0; }
/// Wraps an angle to (-pi, pi].
inline double wrap_pi(double a) {
  a = std::fmod(a + kPi, 2 * kPi);
  if (a <= 0) a += 2 * kPi;
  return a - kPi;
}
/// Wraps an axis-angle difference to (-pi/2, pi/2]: a major axis has no direction.
inline double wrap_half_pi(double a) {
  a = std::fmod(a + kPi / 2, kPi);
  if (a <= 0) a += kPi;
  return a - kPi / 2;
}

}  // namespace gs
