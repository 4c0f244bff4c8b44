// SPDX-License-Identifier: MIT
// Small value types of the world frame (x right, y up, SI units, angles counter-clockwise).
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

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

inline double deg(double rad) { return rad * 180.0 / std::numbers::pi; }
inline double rad(double deg) { return deg * std::numbers::pi / 180.0; }
/// Distance in the infinity norm, max(|a_x - b_x|, |a_y - b_y|): the original's per-axis box.
inline double inf_distance(Vec2 a, Vec2 b) { return std::max(std::abs(a.x - b.x), std::abs(a.y - b.y)); }
/// Wraps an axis-angle difference to (-pi/2, pi/2]: a major axis has no direction.
inline double wrap_half_pi(double a) {
  constexpr double pi = std::numbers::pi;
  a = std::fmod(a + pi / 2, pi);
  if (a <= 0) a += pi;
  return a - pi / 2;
}

}  // namespace gs
