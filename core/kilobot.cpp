// SPDX-License-Identifier: MIT
#include "core/kilobot.h"

#include <cmath>
#include <numbers>

namespace gs::kilobot {

const char* light_name(int bit) {
  static const char* const names[kLightCount] = {"N", "NE", "E", "SE", "S", "SW", "W", "NW"};
  return bit >= 0 && bit < kLightCount ? names[bit] : "?";
}

double light_angle_rad(int bit) { return std::numbers::pi / 2 - bit * (std::numbers::pi / 4); }

Lights light_positions(const RigDef& rig) {
  Lights l;
  if (rig.light_x_m.size() == kLightCount && rig.light_y_m.size() == kLightCount &&
      rig.light_z_m.size() == kLightCount) {
    for (int k = 0; k < kLightCount; ++k) l[k] = {rig.light_x_m[k], rig.light_y_m[k], rig.light_z_m[k]};
    return l;
  }
  const double cx = rig.table_width_m / 2, cy = rig.table_height_m / 2, h = rig.light_square_m / 2;
  for (int k = 0; k < kLightCount; ++k) {
    // Edge midpoints for N/E/S/W (even bits), corners for the diagonals (odd bits).
    const double a = light_angle_rad(k);
    const double ux = std::abs(std::cos(a)) < 1e-9 ? 0.0 : (std::cos(a) > 0 ? 1.0 : -1.0);
    const double uy = std::abs(std::sin(a)) < 1e-9 ? 0.0 : (std::sin(a) > 0 ? 1.0 : -1.0);
    l[k] = {cx + h * ux, cy + h * uy, rig.light_height_m};
  }
  return l;
}

Vec2 light_direction(const Lights& lights, Vec2 p, unsigned mask) {
  Vec2 sum;
  double wsum = 0;
  for (int k = 0; k < kLightCount; ++k) {
    if (!(mask & (1u << k))) continue;
    const Vec2 d{lights[k].x_m - p.x, lights[k].y_m - p.y};
    const double r = norm(d);
    if (r <= 0) continue;
    const double w = 1.0 / (r * r + lights[k].z_m * lights[k].z_m);
    sum = sum + (w / r) * d;
    wsum += w;
  }
  const double n = norm(sum);
  if (wsum <= 0 || n <= 1e-9 * wsum) return {};
  return (1.0 / n) * sum;
}

unsigned choose_lights(const KilobotDef& kb, Vec2 u, double t_s) {
  if (u.x == 0 && u.y == 0) return 0;
  // s in [0, 8): light position of u's direction, 0 = N, increasing clockwise.
  double s = std::fmod((std::numbers::pi / 2 - std::atan2(u.y, u.x)) / (std::numbers::pi / 4), 8.0);
  if (s < 0) s += 8.0;
  if (kb.light_choice == LightChoice::nearest) return 1u << (int(std::lround(s)) % kLightCount);
  const int k0 = int(std::floor(s)) % kLightCount;
  const double f = s - std::floor(s);  // closeness to the next light
  double phase = std::fmod(t_s, kb.share_period_s) / kb.share_period_s;
  if (phase < 0) phase += 1;
  return 1u << (phase < 1.0 - f ? k0 : (k0 + 1) % kLightCount);
}

double box2d_damping_per_s(double tau, double h) { return std::expm1(h / tau) / h; }

}  // namespace gs::kilobot
