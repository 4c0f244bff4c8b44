// SPDX-License-Identifier: MIT
// The checks of a finished Scenario that its fields' ranges cannot express: start layouts and
// sizes that Box2D cannot resolve, and combinations of fields.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <numbers>

#include "core/error.h"
#include "core/input_limits.h"
#include "core/scenario_fields.h"

namespace gs::scenario_detail {
namespace {

// Start layouts and sizes that Box2D cannot resolve. `bad(field, message)` throws.
template <class Bad>
void validate_bodies(const Scenario& s, const Origins& origins, Bad&& bad) {
  const auto& w = s.workspace;
  const auto& r = s.robots;
  const double x_lo = w.wall_inset_m, x_hi = w.width_m - w.wall_inset_m;
  const double y_lo = w.wall_inset_m, y_hi = w.height_m - w.wall_inset_m;
  const double free_w = x_hi - x_lo, free_h = y_hi - y_lo;
  // Box2D stores positions as 32-bit floats: at coordinate X the resolution is X * 1.2e-7 units.
  const double extent = std::max(w.width_m, w.height_m);
  if (r.radius_m < 1e-4 * extent)
    bad("robots.radius_m", fmt::format("{} m is too small for a {} m workspace: Box2D stores positions as 32-bit "
                                       "floats (1 m = 1 unit), whose resolution there is {:.2g} m; the radius "
                                       "must be at least 1e-4 of the workspace's largest side ({} m)",
                                       r.radius_m, extent, extent * 1.2e-7, 1e-4 * extent));
  // No layout can place more discs than the densest packing (hexagonal, pi / sqrt(12) of the area).
  const double disc_m2 = std::numbers::pi * r.radius_m * r.radius_m;
  const double max_fit = 0.9069 * free_w * free_h / disc_m2;
  if (double(r.count) > max_fit)
    bad("robots.count", fmt::format("{} robots of radius {} m cannot fit in the {} x {} m free region: even the "
                                    "densest packing holds at most {:.0f}",
                                    r.count, r.radius_m, free_w, free_h, std::floor(max_fit)));
  // Box2D's position solver removes 20 % of an overlap per iteration (Baumgarte 0.2), at most
  // 0.2 units (b2_maxLinearCorrection), leaving 0.005 units (b2_linearSlop). An overlap of 5 % of
  // a diameter is gone within the first step; deeper start overlaps pack the grid under pressure
  // and throw the robots apart.
  const double slop_m = std::max(0.005, 0.05 * 2 * r.radius_m);
  if (r.layout == Layout::grid) {
    if (r.count > 1 && r.grid_pitch_m < 2 * r.radius_m - slop_m)
      bad("robots.grid_pitch_m",
          fmt::format("{} m is less than a robot diameter ({} m) minus the overlap Box2D's solver resolves at "
                      "the start ({:.3g} m, 5 % of a diameter): the robots would be thrown apart",
                      r.grid_pitch_m, 2 * r.radius_m, slop_m));
    // Robot i starts at (x0 + pitch (i % columns), y0 + pitch (i / columns)), computed as
    // robot_start_positions does; a centre outside the free region (as World checks it) would
    // start inside a wall. Row 1 is the longest (min(count, columns) robots), the last row the
    // highest. The field named is the key placing that row that the input set last (an override
    // of robots.count in a sweep rather than the file's grid_y0_m), else the row's start.
    const long cols = std::min<long>(r.count, r.grid_columns);
    const long rows = (long(r.count) + r.grid_columns - 1) / r.grid_columns;
    const double x_end = r.grid_x0_m + r.grid_pitch_m * double(cols - 1);
    const double y_end = r.grid_y0_m + r.grid_pitch_m * double(rows - 1);
    const double lo = w.wall_inset_m - 1e-9;
    auto key = [&](std::initializer_list<const char*> keys) {
      const char* last = *keys.begin();
      long order = 0;
      for (const char* k : keys)
        if (const Origin* o = origins.find(k); o && o->order > order) {
          last = k;
          order = o->order;
        }
      return std::string(last);
    };
    const std::string x_region = fmt::format(
        "the free region [{:.6g}, {:.6g}] m of the robots' centres (workspace.wall_inset_m "
        "to width_m - wall_inset_m)",
        x_lo, x_hi);
    const std::string y_region = fmt::format(
        "the free region [{:.6g}, {:.6g}] m of the robots' centres (workspace.wall_inset_m "
        "to height_m - wall_inset_m)",
        y_lo, y_hi);
    if (r.grid_x0_m < lo)
      bad(key({"robots.grid_x0_m"}),
          fmt::format("row 1 of the grid starts at x = {} m, outside {}", r.grid_x0_m, x_region));
    if (x_end > w.width_m - lo)
      bad(key({"robots.grid_x0_m", "robots.grid_pitch_m", "robots.grid_columns", "robots.count"}),
          fmt::format("row 1 of the grid ({} robots, grid_x0_m + {} x grid_pitch_m) reaches x = {:.6g} m, beyond {}",
                      cols, cols - 1, x_end, x_region));
    if (r.grid_y0_m < lo)
      bad(key({"robots.grid_y0_m"}),
          fmt::format("row 1 of the grid lies at y = {} m, outside {}", r.grid_y0_m, y_region));
    if (y_end > w.height_m - lo)
      bad(key({"robots.grid_y0_m", "robots.grid_pitch_m", "robots.grid_columns", "robots.count"}),
          fmt::format("row {} of the grid (the last: {} robots in rows of grid_columns = {}, grid_y0_m + {} x "
                      "grid_pitch_m) reaches y = {:.6g} m, beyond {}",
                      rows, r.count, r.grid_columns, rows - 1, y_end, y_region));
  } else {
    if (r.count > kMaxRandomLayoutRobots)
      bad("robots.count", fmt::format("{} robots in a random layout: at most {} (each robot is placed by rejection "
                                      "against all placed ones, O(n^2)); use layout = \"grid\" for more",
                                      r.count, kMaxRandomLayoutRobots));
    const double bw = r.box_x1_m - r.box_x0_m, bh = r.box_y1_m - r.box_y0_m;
    if (bw < 2 * r.radius_m || bh < 2 * r.radius_m)
      bad("robots.box_x1_m",
          fmt::format("the random box is {} x {} m, smaller than one robot (diameter {} m)", bw, bh, 2 * r.radius_m));
    if (r.box_x0_m < x_lo - 1e-9 || r.box_x1_m > x_hi + 1e-9 || r.box_y0_m < y_lo - 1e-9 || r.box_y1_m > y_hi + 1e-9)
      bad("robots.box_x0_m", fmt::format("the random box [{}, {}] x [{}, {}] m is not inside the free region "
                                         "[{}, {}] x [{}, {}] m",
                                         r.box_x0_m, r.box_x1_m, r.box_y0_m, r.box_y1_m, x_lo, x_hi, y_lo, y_hi));
    // Random sequential placement jams at 54.7 % of the area covered; this bound (47 %, count * (2r)^2
    // <= 0.6 * area) leaves it room to finish.
    if (r.count * 4 * r.radius_m * r.radius_m > 0.6 * bw * bh)
      bad("robots.count",
          fmt::format("{} robots of radius {} m do not fit in the {} x {} m random box: random "
                      "placement needs count * (2 r)^2 <= 0.6 * box area, at most {:.0f} robots",
                      r.count, r.radius_m, bw, bh, std::floor(0.6 * bw * bh / (4 * r.radius_m * r.radius_m))));
  }
  const auto& o = s.object;
  if (o.kind == ObjectKind::rectangle && (o.x_m < x_lo || o.x_m > x_hi || o.y_m < y_lo || o.y_m > y_hi))
    bad("object.x_m", fmt::format("the object's centre ({}, {}) m is outside the free region [{}, {}] x [{}, {}] m "
                                  "(Box2D would start it inside a wall)",
                                  o.x_m, o.y_m, x_lo, x_hi, y_lo, y_hi));
  // The object must not start on the robots: Box2D would push the overlapping bodies apart in
  // the first steps and knock the object off its start pose (an object at (8, 24, 0) beside the
  // pose preset's grid turns by 30 deg within 2 s). Grid: every robot's disc against the
  // rectangle, deeper than the slop above; random: the box the robots' centres are drawn from,
  // grown by a radius.
  if (o.kind == ObjectKind::rectangle) {
    const Vec2 e = dir(o.theta_rad), n = perp(e), O{o.x_m, o.y_m};
    const double a = o.length_m / 2, b = o.width_m / 2;
    // Distance from p to the rectangle (0 inside).
    auto gap = [&](Vec2 p) {
      const double u = std::max(std::abs(dot(p - O, e)) - a, 0.0), v = std::max(std::abs(dot(p - O, n)) - b, 0.0);
      return std::hypot(u, v);
    };
    const std::string pose = fmt::format("the object's start pose ({:.6g}, {:.6g}, {:.6g} rad), {} x {} m,", o.x_m,
                                         o.y_m, o.theta_rad, o.length_m, o.width_m);
    if (r.layout == Layout::grid) {
      for (int i = 0; i < r.count; ++i) {
        const Vec2 p{r.grid_x0_m + r.grid_pitch_m * (i % r.grid_columns),
                     r.grid_y0_m + r.grid_pitch_m * (i / r.grid_columns)};
        if (gap(p) < r.radius_m - slop_m)  // touching is fine: Box2D resolves the slop at once
          bad("object.x_m", fmt::format("{} overlaps the robots' start grid: robot {} at ({:.6g}, {:.6g}) m lies "
                                        "{:.3g} m deep in the object (radius {} m); move the object or the grid",
                                        pose, i, p.x, p.y, r.radius_m - gap(p), r.radius_m));
      }
    } else {
      // The rectangle and the grown box are convex: they overlap unless an axis of either separates them.
      const std::array<Vec2, 4> corners{O + a * e + b * n, O - a * e + b * n, O - a * e - b * n, O + a * e - b * n};
      const double x0 = r.box_x0_m - r.radius_m, x1 = r.box_x1_m + r.radius_m;
      const double y0 = r.box_y0_m - r.radius_m, y1 = r.box_y1_m + r.radius_m;
      const std::array<Vec2, 4> box{Vec2{x0, y0}, Vec2{x1, y0}, Vec2{x1, y1}, Vec2{x0, y1}};
      auto separated = [](const std::array<Vec2, 4>& p, const std::array<Vec2, 4>& q, Vec2 axis) {
        double plo = 1e300, phi = -1e300, qlo = 1e300, qhi = -1e300;
        for (const Vec2& v : p) plo = std::min(plo, dot(v, axis)), phi = std::max(phi, dot(v, axis));
        for (const Vec2& v : q) qlo = std::min(qlo, dot(v, axis)), qhi = std::max(qhi, dot(v, axis));
        return phi <= qlo || qhi <= plo;
      };
      bool apart = false;
      for (Vec2 axis : {Vec2{1, 0}, Vec2{0, 1}, e, n}) apart = apart || separated(corners, box, axis);
      if (!apart)
        bad("object.x_m", fmt::format("{} overlaps the random layout's box [{}, {}] x [{}, {}] m, where robots may "
                                      "start; move the object or the box",
                                      pose, r.box_x0_m, r.box_x1_m, r.box_y0_m, r.box_y1_m));
    }
  }
  if (o.kind == ObjectKind::door &&
      (o.pivot_x_m < 0 || o.pivot_x_m > w.width_m || o.pivot_y_m < 0 || o.pivot_y_m > w.height_m))
    bad("object.pivot_x_m", fmt::format("the door's pivot ({}, {}) m is outside the workspace [0, {}] x [0, {}] m",
                                        o.pivot_x_m, o.pivot_y_m, w.width_m, w.height_m));
  if (o.kind != ObjectKind::none && o.length_m > std::hypot(free_w, free_h))
    bad("object.length_m",
        fmt::format("{} m is longer than the free region's diagonal ({} m)", o.length_m, std::hypot(free_w, free_h)));
}

}  // namespace

void validate(const Scenario& s, const std::string& source, const Origins& origins) {
  // The message names the line of the field's key where the input set it, and the key as written.
  auto bad = [&](const std::string& field, const std::string& msg) {
    if (const Origin* o = origins.find(field)) input_error(o->source, o->line, o->label, msg);
    input_error(source, 0, field, msg);
  };
  const auto& w = s.workspace;
  if (2 * w.wall_inset_m >= std::min(w.width_m, w.height_m))
    bad("workspace.wall_inset_m", "walls leave no free region");
  const auto& c = s.controller;
  if (c.hysteresis.var_min_m2 > c.hysteresis.var_max_m2)
    bad("controller.hysteresis.var_min_m2", "must not exceed var_max_m2");
  if (c.orientation.targets_rad.empty()) bad("controller.orientation.targets_rad", "needs at least one target");
  if (c.line.a == 0.0 && c.line.b == 0.0) bad("controller.line.a", "a and b cannot both be 0");
  validate_bodies(s, origins, bad);
  const auto& rig = s.rig;
  const std::size_t nl = rig.light_x_m.size();
  if (nl != rig.light_y_m.size() || nl != rig.light_z_m.size() || (nl != 0 && nl != 8))
    bad("rig.light_x_m", "light_x_m, light_y_m and light_z_m must all be empty or all hold 8 values (N..NW)");
  for (double m : s.kilobot.program_masks)
    if (m != std::floor(m) || m < 0 || m > 255)
      bad("kilobot.program_masks", fmt::format("{} is not a light mask (an integer 0..255)", m));
  static_assert(kMaxSteps == 1e9, "the message below states the limit");
  if (s.run.duration_s / s.physics.dt_s > kMaxSteps)
    bad("run.duration_s",
        fmt::format("{} s at {} s per step is more than 1e9 steps", s.run.duration_s, s.physics.dt_s));
}

}  // namespace gs::scenario_detail
