// SPDX-License-Identifier: MIT
#include "render/geometry.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace gs::render {
namespace {

struct Colour {
  float r, g, b, a;
};
Colour colour(Rgb c, double alpha = 1.0) {
  return {c.r / 255.0f, c.g / 255.0f, c.b / 255.0f, static_cast<float>(alpha)};
}
/// Mixes a colour toward white (for trails, drawn opaque so overlapping segments do not darken).
Rgb lighten(Rgb c, double k) {
  auto m = [k](std::uint8_t v) { return static_cast<std::uint8_t>(std::lround(v + (255 - v) * k)); };
  return {m(c.r), m(c.g), m(c.b)};
}

struct P {
  double x, y;
};

class Builder {
 public:
  explicit Builder(std::vector<Vertex>& out) : out_(out) {}

  void tri(P a, P b, P c, Colour k) {
    put(a, k, 0, 0, 0, 0);
    put(b, k, 0, 0, 0, 0);
    put(c, k, 0, 0, 0, 0);
  }
  void quad(P a, P b, P c, P d, Colour k) {
    tri(a, b, c, k);
    tri(a, c, d, k);
  }
  void rect(double x0, double y0, double x1, double y1, Colour k) { quad({x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}, k); }
  /// A disc (inner = 0) or ring of radii in pixels, drawn on a quad one pixel larger.
  void disc(P c, double outer, Colour k, double inner = 0.0) {
    const double e = outer + 1.0;
    const P p[4] = {{c.x - e, c.y - e}, {c.x + e, c.y - e}, {c.x + e, c.y + e}, {c.x - e, c.y + e}};
    const int idx[6] = {0, 1, 2, 0, 2, 3};
    for (int i : idx) put(p[i], k, p[i].x - c.x, p[i].y - c.y, outer, inner);
  }
  /// A segment of width w pixels with square ends extended by w/2 (so polylines join cleanly).
  void segment(P a, P b, double w, Colour k) {
    double dx = b.x - a.x, dy = b.y - a.y;
    const double len = std::hypot(dx, dy);
    if (len < 1e-9) return;
    dx /= len;
    dy /= len;
    const double h = 0.5 * w;
    const P a2{a.x - dx * h, a.y - dy * h}, b2{b.x + dx * h, b.y + dy * h};
    const double nx = -dy * h, ny = dx * h;
    quad({a2.x + nx, a2.y + ny}, {b2.x + nx, b2.y + ny}, {b2.x - nx, b2.y - ny}, {a2.x - nx, a2.y - ny}, k);
  }
  void polyline(const std::vector<P>& pts, double w, Colour k, bool closed) {
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) segment(pts[i], pts[i + 1], w, k);
    if (closed && pts.size() > 2) segment(pts.back(), pts.front(), w, k);
  }

 private:
  void put(P p, Colour k, double u, double v, double outer, double inner) {
    out_.push_back({static_cast<float>(p.x), static_cast<float>(p.y), k.r, k.g, k.b, k.a, static_cast<float>(u),
                    static_cast<float>(v), static_cast<float>(outer), static_cast<float>(inner)});
  }
  std::vector<Vertex>& out_;
};

/// Corners of a rectangle of `length` along the direction `theta` and `width` across it.
std::array<P, 4> box_corners(const ViewTransform& t, Vec2 c, double length, double width, double theta) {
  const double ex = std::cos(theta), ey = std::sin(theta);  // major axis
  const double nx = -ey, ny = ex;                           // minor axis
  const double hl = 0.5 * length, hw = 0.5 * width;
  std::array<P, 4> out;
  const double s[4][2] = {{hl, hw}, {-hl, hw}, {-hl, -hw}, {hl, -hw}};
  for (int i = 0; i < 4; ++i) {
    const double x = c.x + s[i][0] * ex + s[i][1] * nx;
    const double y = c.y + s[i][0] * ey + s[i][1] * ny;
    out[static_cast<std::size_t>(i)] = {t.px(x), t.py(y)};
  }
  return out;
}

/// Clips the line a x + b y + c = 0 to the rectangle [0, w] x [0, h]; false if it misses.
bool clip_line(const TargetLine& l, double w, double h, Vec2& p0, Vec2& p1) {
  std::vector<Vec2> hits;
  auto add = [&](double x, double y) {
    const double eps = 1e-9 * (w + h);
    if (x < -eps || x > w + eps || y < -eps || y > h + eps) return;
    for (const Vec2& q : hits)
      if (std::abs(q.x - x) < eps && std::abs(q.y - y) < eps) return;
    hits.push_back({x, y});
  };
  if (l.b != 0.0) {
    add(0.0, -l.c / l.b);
    add(w, -(l.a * w + l.c) / l.b);
  }
  if (l.a != 0.0) {
    add(-l.c / l.a, 0.0);
    add(-(l.b * h + l.c) / l.a, h);
  }
  if (hits.size() < 2) return false;
  p0 = hits[0];
  p1 = hits[1];
  return true;
}

struct Box {
  double x0, y0, x1, y1;
};
/// Fills `outer` minus `inner` (inner inside outer) with four non-overlapping bands.
void frame(Builder& g, Box o, Box i, Colour k) {
  g.rect(o.x0, o.y0, o.x1, i.y0, k);  // top
  g.rect(o.x0, i.y1, o.x1, o.y1, k);  // bottom
  g.rect(o.x0, i.y0, i.x0, i.y1, k);  // left
  g.rect(i.x1, i.y0, o.x1, i.y1, k);  // right
}

}  // namespace

EllipseAxes covariance_ellipse(const SwarmStats& s, double sigma) {
  const double a = s.var_x_m2, d = s.var_y_m2, b = s.cov_xy_m2;
  const double mid = 0.5 * (a + d);
  const double rad = std::sqrt(0.25 * (a - d) * (a - d) + b * b);
  const double l1 = std::max(0.0, mid + rad), l2 = std::max(0.0, mid - rad);
  EllipseAxes e;
  e.major_full_m = 2.0 * sigma * std::sqrt(l1);
  e.minor_full_m = 2.0 * sigma * std::sqrt(l2);
  e.angle_rad = 0.5 * std::atan2(2.0 * b, a - d);
  return e;
}

std::vector<Vertex> build_geometry(const Scene& scene, const ViewSettings& view, const ViewTransform& t) {
  std::vector<Vertex> out;
  out.reserve(6 * scene.robots.size() + 6 * (scene.mean_trail_m.size() + scene.object_trail_m.size()) + 2048);
  Builder g(out);
  const Palette& pal = view.palette;
  const double s = t.scale_px_per_m;
  const double W = scene.workspace_width_m, H = scene.workspace_height_m;
  const double line_px = std::max(1.5, view.height_px / 360.0);
  auto pt = [&](Vec2 v) { return P{t.px(v.x), t.py(v.y)}; };

  // The framebuffer is cleared to the floor colour (a clear is far cheaper than a full-screen
  // fill at 4x MSAA); the background outside the workspace and the walls are drawn as bands
  // around it, so no pixel is filled twice.
  const double fw = view.width_px, fh = view.height_px;
  const double x0 = t.px(0), x1 = t.px(W), y0 = t.py(H), y1 = t.py(0);  // y0 < y1 (y down)
  frame(g, {0, 0, fw, fh}, {x0, y0, x1, y1}, colour(pal.background));
  const double wt = std::clamp(scene.wall_thickness_m, 0.0, 0.5 * std::min(W, H));
  frame(g, {x0, y0, x1, y1}, {t.px(wt), t.py(H - wt), t.px(W - wt), t.py(wt)}, colour(pal.wall));

  if (scene.target_line) {
    Vec2 a, b;
    if (clip_line(*scene.target_line, W, H, a, b)) g.segment(pt(a), pt(b), line_px, colour(pal.target));
  }
  if (view.draw_trails) {
    auto trail = [&](const std::vector<Vec2>& tr, Rgb c) {
      std::vector<P> pts;
      pts.reserve(tr.size());
      for (const Vec2& v : tr) pts.push_back(pt(v));
      g.polyline(pts, std::max(1.0, 0.6 * line_px), colour(lighten(c, 0.45)), false);
    };
    trail(scene.object_trail_m, pal.object);
    trail(scene.mean_trail_m, pal.mean);
  }
  if (scene.target_pose) {
    const TargetPose& tp = *scene.target_pose;
    const auto c = box_corners(t, tp.centre_m, tp.length_m, tp.width_m, tp.theta_rad);
    g.polyline({c[0], c[1], c[2], c[3]}, line_px, colour(pal.target), true);
  }
  const ObjectShape& ob = scene.object;
  if (ob.kind != ObjectKind::none) {
    const auto c = box_corners(t, ob.centre_m, ob.length_m, ob.width_m, ob.theta_rad);
    g.quad(c[0], c[1], c[2], c[3], colour(pal.object));
    if (ob.kind == ObjectKind::door && ob.pivot_radius_m > 0.0) {
      g.disc(pt(ob.pivot_m), ob.pivot_radius_m * s, colour(pal.pivot));
    }
  }
  for (const Robot& r : scene.robots) {
    g.disc({t.px(r.x_m), t.py(r.y_m)}, std::max(0.75, r.radius_m * s),
           colour(r.contact ? pal.robot_contact : pal.robot));
  }
  // Markers are 0.25 m across on the paper's 20-75 m workspaces; on the 1.5 m rig that would cover
  // a fifth of the table, so they are capped at 1.5 % of the image height (unchanged for the paper's
  // scenes at 640x360 and 1280x720).
  const double marker_px = std::max(3.0, std::min(0.25 * s, 0.015 * view.height_px));
  if (scene.swarm) {
    const SwarmStats& st = *scene.swarm;
    const EllipseAxes e = covariance_ellipse(st, view.ellipse_sigma);
    const double ca = std::cos(e.angle_rad), sa = std::sin(e.angle_rad);
    std::vector<P> pts;
    constexpr int kSegments = 72;
    for (int i = 0; i < kSegments; ++i) {
      const double phi = 2.0 * std::numbers::pi * i / kSegments;
      const double lx = 0.5 * e.major_full_m * std::cos(phi), ly = 0.5 * e.minor_full_m * std::sin(phi);
      pts.push_back(pt({st.mean_m.x + lx * ca - ly * sa, st.mean_m.y + lx * sa + ly * ca}));
    }
    g.polyline(pts, line_px, colour(pal.mean), true);
    g.disc(pt(st.mean_m), marker_px, colour(pal.mean));
    if (scene.input_N) {
      const Vec2 u = *scene.input_N;
      const double mag = std::hypot(u.x, u.y);
      const double len_m = std::min(mag * view.arrow_m_per_N, view.arrow_max_m);
      if (mag > 0.0 && len_m * s > 1.0) {
        const double dx = u.x / mag, dy = u.y / mag;
        const P a = pt(st.mean_m);
        const P b = pt({st.mean_m.x + dx * len_m, st.mean_m.y + dy * len_m});
        // Pixel-space direction (y down).
        const double pdx = b.x - a.x, pdy = b.y - a.y, plen = std::hypot(pdx, pdy);
        const double ux = pdx / plen, uy = pdy / plen;
        const double head = std::min(plen, 4.0 * line_px + 6.0);
        const P base{b.x - ux * head, b.y - uy * head};
        g.segment(a, base, 1.5 * line_px, colour(pal.input_arrow));
        const double hw = 0.55 * head;
        g.tri(b, {base.x - uy * hw, base.y + ux * hw}, {base.x + uy * hw, base.y - ux * hw}, colour(pal.input_arrow));
      }
    }
  }
  if (scene.goal_m) {
    const P c = pt(*scene.goal_m);
    g.disc(c, marker_px + line_px, colour(pal.input_arrow));
    g.disc(c, marker_px, colour(pal.goal));
  }
  if (ob.kind != ObjectKind::none) {
    const P c = pt(ob.centre_m);
    g.disc(c, marker_px + line_px, colour(pal.input_arrow));
    g.disc(c, marker_px, colour(pal.com));
  }
  return out;
}

}  // namespace gs::render
