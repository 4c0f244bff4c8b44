// SPDX-License-Identifier: MIT
// gs::render::build_geometry: turns a Scene into one list of triangles in pixel coordinates.
//
// Why it exists: it keeps all drawing decisions (what, where, what colour, in which order) in
// plain CPU code, so the GL side is one vertex buffer and one draw call. Discs (robots, markers)
// are quads whose fragments compute the distance to the centre and fade over one pixel at the
// rim (a soft edge, not `discard`), so edges look smooth; polygons rely on 4x MSAA.
#pragma once

#include <vector>

#include "render/scene.h"
#include "render/view.h"

namespace gs::render {

/// One vertex: pixel position (y down), straight RGBA colour in [0,1], and a disc term:
/// (u, v) = offset from the disc centre in pixels, outer and inner radius in pixels. outer = 0
/// marks a solid (non-disc) triangle; inner > 0 makes a ring.
struct Vertex {
  float x, y;
  float r, g, b, a;
  float u, v, outer, inner;
};

/// Triangles (3 vertices each) in painter's order.
std::vector<Vertex> build_geometry(const Scene& scene, const ViewSettings& view, const ViewTransform& t);

/// Full axes (not half-axes) and angle of the covariance ellipse at `sigma` standard deviations:
/// eigenvalues of [[var_x, cov], [cov, var_y]]; full axis = 2 * sigma * sqrt(lambda); the angle
/// of the first axis is 0.5 * atan2(2 cov, var_x - var_y), as the original simulations drew it
/// (a red ellipse on the mean, full axes 3 sqrt(lambda): sigma = 1.5).
struct EllipseAxes {
  double major_full_m = 0.0;
  double minor_full_m = 0.0;
  double angle_rad = 0.0;
};
EllipseAxes covariance_ellipse(const SwarmStats& s, double sigma);

}  // namespace gs::render
