// SPDX-License-Identifier: MIT
// The kilobot rig and motion model shared by the simulator (lights mode) and the fit.
//
// Why it exists: the simulator turns the controller's global input into lit lights and every
// robot's drive force, and the fit (fit/) models a recorded robot's motion from the recorded light
// masks. Both must use the same geometry and the same phototaxis rule, so it lives here once.
//
// Model: a robot at p drives toward the lit lights. Each lit light k contributes the unit vector
// from p to its ground position, weighted by its intensity 1/(|L_k - p|^2 + z_k^2) (inverse square
// of the 3-D distance); the sum's direction is the heading. Its velocity follows a first-order
// response toward speed_mps along that heading: dv/dt = (v_target - v) / response_time_s.
#pragma once

#include <array>
#include <cstdint>

#include "core/geometry.h"
#include "core/scenario.h"

namespace gs::kilobot {

inline constexpr int kLightCount = 8;
/// "N", "NE", ..., "NW" for bits 0..7.
const char* light_name(int bit);
/// Compass angle of light bit k from +x (east), rad: N = pi/2, NE = pi/4, ..., NW = 3pi/4.
double light_angle_rad(int bit);

struct Light {
  double x_m = 0, y_m = 0, z_m = 0;  ///< table frame; z above the table plane
};
using Lights = std::array<Light, kLightCount>;
/// The eight light positions of a rig (defaults: the square's vertices, see RigDef).
Lights light_positions(const RigDef& rig);

/// Unit heading from p toward the lit lights of `mask` (see the file comment); {0,0} when the mask
/// is 0 or the lit lights cancel.
Vec2 light_direction(const Lights& lights, Vec2 p, unsigned mask);

/// The light mask for a global input direction u at time t_s (0 when u is zero).
unsigned choose_lights(const KilobotDef& kb, Vec2 u, double t_s);

/// The Box2D 2.4 linear damping c whose per-step factor 1/(1 + h c) equals exp(-h / tau), so the
/// stepped velocity is the exact first-order response to a piecewise constant drive.
double box2d_damping_per_s(double response_time_s, double dt_s);

/// Gain on the drive force so that the mean velocity along the heading is speed_mps despite a
/// Gaussian heading error of sd sigma (E[cos] = exp(-sigma^2 / 2)).
inline double heading_noise_gain(double sigma_rad) { return std::exp(0.5 * sigma_rad * sigma_rad); }

}  // namespace gs::kilobot
