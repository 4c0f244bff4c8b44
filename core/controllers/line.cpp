// SPDX-License-Identifier: MIT
#include "core/controllers/line.h"

#include <cmath>

namespace gs {
namespace {
double sgn(double v) { return v > 0 ? 1.0 : (v < 0 ? -1.0 : 0.0); }
}  // namespace

double perpendicular_angle(const Line& l, double near_rad) {
  const double normal = std::atan2(l.b, l.a);
  return near_rad + wrap_half_pi(normal - near_rad);
}

Vec2 line_goal_paper(Pose o, const Line& l, double goal_theta, double k_p, double k_tau) {
  const Vec2 O = o.position(), P = nearest_point(l, O);
  const double dtheta = goal_theta - o.theta_rad;
  return {O.x + k_p * (O.x - P.x) + k_tau * sgn(O.x - P.x) * dtheta,
          O.y + k_p * (O.y - P.y) + k_tau * sgn(O.y - P.y) * dtheta};
}

Vec2 line_goal_original(Pose o, const Line& l, double goal_theta, double k_p, double k_o, double clamp_m) {
  const Vec2 O = o.position(), P = nearest_point(l, O), e = dir(o.theta_rad);
  const double d = goal_theta - o.theta_rad;  // the original's Delta_U = theta*_U - theta_U
  const double s = sgn(d);
  if (k_p * (O.x - P.x) - k_o * d < clamp_m)
    return {O.x + (k_p * (O.x - P.x) + k_o * std::abs(d)) * e.x, O.y + (s * k_p * (O.y - P.y) - k_o * d) * e.y};
  return O - (s * clamp_m) * e;
}

}  // namespace gs
