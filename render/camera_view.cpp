// SPDX-License-Identifier: MIT
#include "render/camera_view.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <thread>

#include "core/error.h"

namespace gs::render {
namespace {

constexpr int kTile = 16;
constexpr int kSub = 3;  // samples per pixel and axis where a robot or the object may be

std::uint64_t splitmix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}
double unit(std::uint64_t x) { return double(x >> 11) * 0x1.0p-53; }

// The LED colours kilobots show (linear RGB emission, in units of the white table's radiance).
constexpr std::array<std::array<float, 3>, 4> kLedColours = {
    {{0.25f, 1.0f, 0.35f}, {1.0f, 0.18f, 0.12f}, {0.30f, 0.45f, 1.0f}, {1.0f, 1.0f, 0.95f}}};

// Runs f(0) .. f(n - 1), each on its own thread (f(0) on this one).
template <class F>
void parallel(int n, const F& f) {
  std::vector<std::thread> t;
  for (int i = 1; i < n; ++i) t.emplace_back([&f, i] { f(i); });
  f(0);
  for (auto& th : t) th.join();
}

}  // namespace

// One thing standing on the table, as the rays meet it.
struct CameraView::Prim {
  enum Kind { kRobot, kBox, kPost } kind = kRobot;
  double cx = 0, cy = 0;                 // centre
  double r = 0;                          // robot and post radius
  double ca = 1, sa = 0, a = 0, b = 0;   // box: axis cos/sin, half length and half width
  double h = 0;                          // height of the top
  float e_top = 1;                       // irradiance at the top's centre
  int led = -1;                          // LED colour index; -1 = off
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;  // pixel box (inclusive)
};

CameraView::CameraView(const CameraRig& camera, const CameraGeometry& geometry, const CameraLook& look)
    : camera_(camera),
      geo_(geometry),
      look_(look),
      model_(camera, geometry.rig.table_width_m, geometry.rig.table_height_m),
      lights_(kilobot::light_positions(geometry.rig)) {
  width_ = camera.image_width_px;
  height_ = camera.image_height_px;
  if (width_ <= 0 || height_ <= 0)
    throw Error("camera view: the [camera] table needs image_size_px to render (or give --size)");
  const std::size_t n = std::size_t(width_) * std::size_t(height_);
  p0_.assign(2 * n, std::nanf(""));
  g_.assign(2 * n, 0.0f);
  vignette_.assign(n, 1.0f);
  const double half_diag2 = 0.25 * (double(width_) * width_ + double(height_) * height_);
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x) {
      const std::size_t i = std::size_t(y) * width_ + x;
      TablePoint p0, g;
      if (model_.footprint(x, y, p0, g)) {
        p0_[2 * i] = float(p0.x_m);
        p0_[2 * i + 1] = float(p0.y_m);
        g_[2 * i] = float(g.x_m);
        g_[2 * i + 1] = float(g.y_m);
      }
      const double dx = x - (width_ - 1) / 2.0, dy = y - (height_ - 1) / 2.0;
      vignette_[i] = float(1.0 - look_.vignetting * (dx * dx + dy * dy) / half_diag2);
    }
  frame_.assign(3 * n, 0.0f);
  blur_tmp_.assign(3 * n, 0.0f);
  // Per pixel: the table's (or floor's) reflectance times exposure and vignetting, and the
  // irradiance maps of the room light and of each floodlight.
  const float gain = 255.0f * look_.exposure;
  albedo_.assign(3 * n, 0.0f);
  light_maps_.assign(std::size_t(kilobot::kLightCount + 1) * n, 0.0f);
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x) {
      const std::size_t i = std::size_t(y) * width_ + x;
      if (std::isnan(p0_[2 * i])) continue;
      const float cover = table_cover(x, y);
      for (int c = 0; c < 3; ++c)
        albedo_[3 * i + c] =
            gain * vignette_[i] * (cover * look_.table[std::size_t(c)] + (1 - cover) * look_.floor[std::size_t(c)]);
      light_maps_[i] = irradiance(p0_[2 * i], p0_[2 * i + 1], 0, 0);
      for (int k = 0; k < kilobot::kLightCount; ++k)
        light_maps_[std::size_t(k + 1) * n + i] = irradiance(p0_[2 * i], p0_[2 * i + 1], 0, 1u << k) - light_maps_[i];
    }
  for (int ya = 0; ya < height_; ya += kTile)
    for (int xa = 0; xa < width_; xa += kTile) {
      float lo = 1, hi = 0;
      for (int y = std::max(0, ya - 3); y < std::min(height_, ya + kTile + 3); ++y)
        for (int x = std::max(0, xa - 3); x < std::min(width_, xa + kTile + 3); ++x) {
          const std::size_t i = std::size_t(y) * width_ + x;
          const float c = std::isnan(p0_[2 * i]) ? -1.0f : table_cover(x, y);
          lo = std::min(lo, c);
          hi = std::max(hi, c);
        }
      if (lo != hi) edge_tiles_.push_back({xa, ya});
    }
  noise_.resize(1 << 20);
  std::uint64_t s = splitmix(look_.seed ^ 0x6e6f697365ULL);
  for (std::size_t i = 0; i < noise_.size(); i += 2) {
    const double u1 = 1.0 - unit(s = splitmix(s)), u2 = unit(s = splitmix(s));
    const double rad = std::sqrt(-2.0 * std::log(u1));
    noise_[i] = float(rad * std::cos(6.283185307179586 * u2));
    noise_[i + 1] = float(rad * std::sin(6.283185307179586 * u2));
  }
}

bool CameraView::led_on(std::size_t id) const {
  return unit(splitmix(look_.seed * 0x100000001b3ULL + id)) < look_.led_fraction;
}

float CameraView::irradiance(double x, double y, double z, unsigned mask) const {
  double e = look_.ambient;
  for (int k = 0; k < kilobot::kLightCount; ++k) {
    if (!(mask >> k & 1u)) continue;
    const auto& l = lights_[std::size_t(k)];
    const double dx = l.x_m - x, dy = l.y_m - y, dz = l.z_m - z;
    const double d2 = dx * dx + dy * dy + dz * dz;
    e += look_.light_power * std::max(0.0, dz) / (d2 * std::sqrt(d2));
  }
  return float(e);
}

// Separable Gaussian blur of an RGB float image over rows [y0, y1) and columns [x0, x1), reading
// `src` (the whole image) and writing `dst`; pixels outside the image repeat the edge.
static void blur_rgb(const std::vector<float>& src, std::vector<float>& tmp, std::vector<float>& dst, int w, int h,
                     double sd, int x0, int y0, int x1, int y1) {
  const int rad = std::max(1, int(std::ceil(2.5 * sd)));
  std::vector<float> k(std::size_t(2 * rad + 1));
  float sum = 0;
  for (int i = -rad; i <= rad; ++i) sum += k[std::size_t(i + rad)] = float(std::exp(-0.5 * i * i / (sd * sd)));
  for (auto& v : k) v /= sum;
  const int ty0 = std::max(0, y0 - rad), ty1 = std::min(h, y1 + rad);
  for (int y = ty0; y < ty1; ++y)
    for (int x = x0; x < x1; ++x)
      for (int c = 0; c < 3; ++c) {
        float acc = 0;
        for (int i = -rad; i <= rad; ++i) {
          const int xx = std::clamp(x + i, 0, w - 1);
          acc += k[std::size_t(i + rad)] * src[3 * (std::size_t(y) * w + xx) + c];
        }
        tmp[3 * (std::size_t(y) * w + x) + c] = acc;
      }
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x)
      for (int c = 0; c < 3; ++c) {
        float acc = 0;
        for (int i = -rad; i <= rad; ++i) {
          const int yy = std::clamp(y + i, ty0, ty1 - 1);
          acc += k[std::size_t(i + rad)] * tmp[3 * (std::size_t(yy) * w + x) + c];
        }
        dst[3 * (std::size_t(y) * w + x) + c] = acc;
      }
}

void CameraView::build_background(unsigned mask) {
  // A few backdrops are kept: rig-door's controller switches between two lights every frame.
  ++use_clock_;
  for (std::size_t b = 0; b < backdrops_.size(); ++b)
    if (backdrops_[b].mask == mask) {
      backdrops_[b].used = use_clock_;
      current_ = int(b);
      return;
    }
  const std::size_t n = std::size_t(width_) * height_;
  std::size_t slot = backdrops_.size();
  if (backdrops_.size() >= kBackdrops) {
    slot = 0;
    for (std::size_t b = 1; b < backdrops_.size(); ++b)
      if (backdrops_[b].used < backdrops_[slot].used) slot = b;
  } else {
    backdrops_.emplace_back();
  }
  Backdrop& bd = backdrops_[slot];
  bd.mask = mask;
  bd.used = use_clock_;
  // Irradiance is linear in the lights: the ambient map plus each lit light's map.
  std::vector<const float*> lit = {light_maps_.data()};
  for (int k = 0; k < kilobot::kLightCount; ++k)
    if (mask >> k & 1u) lit.push_back(light_maps_.data() + std::size_t(k + 1) * n);
  bd.irradiance.resize(n);
  bd.radiance.resize(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    float e = 0;
    for (const float* m : lit) e += m[i];
    bd.irradiance[i] = e;
    for (int c = 0; c < 3; ++c) bd.radiance[3 * i + c] = e * albedo_[3 * i + c];
  }
  // The empty table is smooth but at its edge: only the tiles there need the blur.
  bd.blurred = bd.radiance;
  for (const auto& [xa, ya] : edge_tiles_)
    blur_rgb(bd.radiance, blur_tmp_, bd.blurred, width_, height_, look_.blur_px, xa, ya, std::min(width_, xa + kTile),
             std::min(height_, ya + kTile));
  current_ = int(slot);
}

float CameraView::table_cover(int x, int y) const {
  // The table's edge, antialiased: signed distance (inside > 0) over the pixel's size.
  const std::size_t i = std::size_t(y) * width_ + x;
  const std::size_t j = x + 1 < width_ ? i + 1 : i - 1;
  const double px = p0_[2 * i], py = p0_[2 * i + 1];
  const double mpp = std::max(1e-6, double(std::hypot(p0_[2 * j] - px, p0_[2 * j + 1] - py)));
  const double tw = geo_.rig.table_width_m, th = geo_.rig.table_height_m;
  const double d = std::min(std::min(px, tw - px), std::min(py, th - py));
  return float(std::clamp(0.5 + d / mpp, 0.0, 1.0));
}

Image CameraView::render(const CameraScene& s) {
  const int before = current_;
  if (current_ < 0 || backdrops_[std::size_t(current_)].mask != s.light_mask) build_background(s.light_mask);
  const Backdrop& bd = backdrops_[std::size_t(current_)];
  const std::vector<float>& radiance_bg = bd.radiance;
  frame_ = bd.blurred;
  if (current_ != before || radiance_.size() != radiance_bg.size()) {
    radiance_ = radiance_bg;
  } else {
    for (std::size_t i : drawn_)  // last frame's robots and object, undrawn
      for (int ch = 0; ch < 3; ++ch) radiance_[3 * i + ch] = radiance_bg[3 * i + ch];
  }
  drawn_.clear();
  const float gain = 255.0f * look_.exposure;
  const double hr = camera_.robot_height_m, ho = camera_.object_height_m;

  // The things on the table.
  std::vector<Prim> prims;
  prims.reserve(s.robots_m.size() + 2);
  for (std::size_t i = 0; i < s.robots_m.size(); ++i) {
    Prim p;
    p.kind = Prim::kRobot;
    p.cx = s.robots_m[i].x;
    p.cy = s.robots_m[i].y;
    p.r = geo_.robot_radius_m;
    p.h = hr;
    if (led_on(i)) p.led = int(splitmix(look_.seed + 7 * i + 3) % kLedColours.size());
    prims.push_back(p);
  }
  if (s.has_object && s.object_kind != gs::ObjectKind::none) {
    Prim b;
    b.kind = Prim::kBox;
    b.cx = s.object_m.x;
    b.cy = s.object_m.y;
    b.ca = std::cos(s.object_theta_rad);
    b.sa = std::sin(s.object_theta_rad);
    b.a = geo_.object_length_m / 2;
    b.b = geo_.object_width_m / 2;
    b.h = ho;
    prims.push_back(b);
    if (s.object_kind == gs::ObjectKind::door && geo_.pivot_radius_m > 0) {
      Prim p;
      p.kind = Prim::kPost;
      p.cx = geo_.pivot_m.x;
      p.cy = geo_.pivot_m.y;
      p.r = geo_.pivot_radius_m;
      p.h = ho;
      prims.push_back(p);
    }
  }
  // Pixel boxes: the projections of points around each one's top and foot.
  for (auto& p : prims) {
    p.e_top = irradiance(p.cx, p.cy, p.h, s.light_mask);
    double u0 = 1e30, v0 = 1e30, u1 = -1e30, v1 = -1e30;
    auto add = [&](double x, double y, double z) {
      const Pixel q = model_.project(x, y, z);
      if (std::isnan(q.u_px)) return;
      u0 = std::min(u0, q.u_px), u1 = std::max(u1, q.u_px), v0 = std::min(v0, q.v_px), v1 = std::max(v1, q.v_px);
    };
    for (double z : {0.0, p.h})
      if (p.kind == Prim::kBox) {
        for (int sx : {-1, 1})
          for (int sy : {-1, 1})
            add(p.cx + sx * p.a * p.ca - sy * p.b * p.sa, p.cy + sx * p.a * p.sa + sy * p.b * p.ca, z);
      } else {
        for (int k = 0; k < 16; ++k)
          add(p.cx + 1.02 * p.r * std::cos(k * 0.39269908), p.cy + 1.02 * p.r * std::sin(k * 0.39269908), z);
      }
    if (u0 > u1) continue;
    p.x0 = std::max(0, int(std::floor(u0)) - 2);
    p.y0 = std::max(0, int(std::floor(v0)) - 2);
    p.x1 = std::min(width_ - 1, int(std::ceil(u1)) + 2);
    p.y1 = std::min(height_ - 1, int(std::ceil(v1)) + 2);
  }
  // Bin them into tiles.
  const int tx = (width_ + kTile - 1) / kTile, ty = (height_ + kTile - 1) / kTile;
  std::vector<std::vector<int>> tiles(std::size_t(tx) * ty);
  for (int k = 0; k < int(prims.size()); ++k) {
    const auto& p = prims[std::size_t(k)];
    if (p.x1 < p.x0 || p.y1 < p.y0) continue;
    for (int j = p.y0 / kTile; j <= p.y1 / kTile; ++j)
      for (int i = p.x0 / kTile; i <= p.x1 / kTile; ++i) tiles[std::size_t(j) * tx + i].push_back(k);
  }

  const double led_r2 = look_.led_radius_m * look_.led_radius_m;
  const double glow = 1.0 / (2 * look_.led_glow_m * look_.led_glow_m);
  const float obj[3] = {camera_.object_rgb[0] / 255.0f, camera_.object_rgb[1] / 255.0f, camera_.object_rgb[2] / 255.0f};
  std::vector<char> touched(tiles.size(), 0);
  // Two workers, each a half of the tile columns (their pixels and blur rows never overlap).
  const int workers = look_.threads > 0 ? look_.threads : int(std::max(1u, std::thread::hardware_concurrency()));
  std::vector<std::vector<std::size_t>> drawn(static_cast<std::size_t>(workers), std::vector<std::size_t>{});
  auto draw_tiles = [&](int worker) {
    auto& my_drawn = drawn[std::size_t(worker)];
    for (int tj = 0; tj < ty; ++tj)
      for (int ti = worker * tx / workers; ti < (worker + 1) * tx / workers; ++ti) {
        const auto& list = tiles[std::size_t(tj) * tx + ti];
        if (list.empty()) continue;
        const std::size_t drawn_before = my_drawn.size();
        const int xa = ti * kTile, xb = std::min(width_, xa + kTile);
        const int ya = tj * kTile, yb = std::min(height_, ya + kTile);
        for (int y = ya; y < yb; ++y)
          for (int x = xa; x < xb; ++x) {
            const std::size_t i = std::size_t(y) * width_ + x;
            if (std::isnan(p0_[2 * i])) continue;
            // Local linear footprint: derivatives of p0 and g across the pixel.
            const std::size_t ix = x + 1 < width_ ? i + 1 : i, iy = y + 1 < height_ ? i + width_ : i;
            const double sx = x + 1 < width_ ? 1.0 : 0.0, sy = y + 1 < height_ ? 1.0 : 0.0;
            const double p0x = p0_[2 * i], p0y = p0_[2 * i + 1], gx = g_[2 * i], gy = g_[2 * i + 1];
            const double dpxu = sx * (p0_[2 * ix] - p0x), dpyu = sx * (p0_[2 * ix + 1] - p0y);
            const double dpxv = sy * (p0_[2 * iy] - p0x), dpyv = sy * (p0_[2 * iy + 1] - p0y);
            // The things this pixel's rays may meet: the ray's footprint between the table and the
            // tallest top is a short segment; within its half length plus a pixel of a thing's
            // outline, test it sample by sample.
            const double reach = std::abs(dpxu) + std::abs(dpyu) + std::abs(dpxv) + std::abs(dpyv);
            int cand[16];
            int n_cand = 0;
            for (int k : list) {
              const auto& p = prims[std::size_t(k)];
              if (x < p.x0 || x > p.x1 || y < p.y0 || y > p.y1) continue;
              const double mx = p0x + 0.5 * p.h * gx - p.cx, my = p0y + 0.5 * p.h * gy - p.cy;
              const double half = 0.5 * p.h * std::hypot(gx, gy) + reach;
              double d;
              if (p.kind == Prim::kBox) {
                const double lx = std::abs(mx * p.ca + my * p.sa) - p.a, ly = std::abs(-mx * p.sa + my * p.ca) - p.b;
                d = std::hypot(std::max(lx, 0.0), std::max(ly, 0.0)) + std::min(std::max(lx, ly), 0.0);
              } else {
                d = std::hypot(mx, my) - p.r;
              }
              if (d <= half && n_cand < 16) cand[n_cand++] = k;
            }
            if (n_cand == 0) continue;
            const double dgxu = sx * (g_[2 * ix] - gx), dgyu = sx * (g_[2 * ix + 1] - gy);
            const double dgxv = sy * (g_[2 * iy] - gx), dgyv = sy * (g_[2 * iy + 1] - gy);
            float acc[3] = {0, 0, 0};
            int misses = 0;
            for (int b = 0; b < kSub; ++b)
              for (int a = 0; a < kSub; ++a) {
                const double du = (a + 0.5) / kSub - 0.5, dv = (b + 0.5) / kSub - 0.5;
                const double qx = p0x + du * dpxu + dv * dpxv, qy = p0y + du * dpyu + dv * dpyv;
                const double hx = gx + du * dgxu + dv * dgxv, hy = gy + du * dgyu + dv * dgyv;
                double best_z = -1;
                int best = -1;
                bool top = false;
                for (int ci = 0; ci < n_cand; ++ci) {
                  const int k = cand[ci];
                  const auto& p = prims[std::size_t(k)];
                  if (p.h <= best_z) continue;
                  if (p.kind == Prim::kBox) {
                    // In the box's frame; the entry z of the ray's footprint into the rectangle.
                    const double lx = (qx - p.cx) * p.ca + (qy - p.cy) * p.sa;
                    const double ly = -(qx - p.cx) * p.sa + (qy - p.cy) * p.ca;
                    const double gxl = hx * p.ca + hy * p.sa, gyl = -hx * p.sa + hy * p.ca;
                    double zlo = 0, zhi = p.h;
                    auto clip = [&](double l, double g, double half) {
                      if (std::abs(g) < 1e-12) {
                        if (std::abs(l) > half) zhi = -1;
                        return;
                      }
                      double z1 = (-half - l) / g, z2 = (half - l) / g;
                      if (z1 > z2) std::swap(z1, z2);
                      zlo = std::max(zlo, z1);
                      zhi = std::min(zhi, z2);
                    };
                    clip(lx, gxl, p.a);
                    clip(ly, gyl, p.b);
                    if (zhi >= zlo && zhi > best_z) {
                      best_z = zhi;
                      best = k;
                      top = zhi >= p.h - 1e-12;
                    }
                  } else {
                    const double ax = qx - p.cx, ay = qy - p.cy;
                    const double tx_ = ax + p.h * hx, ty_ = ay + p.h * hy;
                    if (tx_ * tx_ + ty_ * ty_ <= p.r * p.r) {
                      best_z = p.h;
                      best = k;
                      top = true;
                      continue;
                    }
                    const double gg = hx * hx + hy * hy;
                    if (gg < 1e-12) continue;
                    const double ag = ax * hx + ay * hy, aa = ax * ax + ay * ay - p.r * p.r;
                    const double disc = ag * ag - gg * aa;
                    if (disc < 0) continue;
                    const double zh = (-ag + std::sqrt(disc)) / gg;
                    if (zh >= 0 && zh < p.h && zh > best_z) {
                      best_z = zh;
                      best = k;
                      top = false;
                    }
                  }
                }
                if (best < 0) {
                  ++misses;
                  continue;
                }
                const auto& p = prims[std::size_t(best)];
                const double px = qx + best_z * hx, py = qy + best_z * hy;
                float c[3];
                if (p.kind == Prim::kRobot) {
                  if (top) {
                    for (int ch = 0; ch < 3; ++ch) c[ch] = look_.robot[std::size_t(ch)] * p.e_top;
                    if (p.led >= 0) {
                      const double d2 = (px - p.cx) * (px - p.cx) + (py - p.cy) * (py - p.cy);
                      const float em = float((d2 <= led_r2 ? 2.0 : 0.0) + 0.6 * std::exp(-d2 * glow));
                      for (int ch = 0; ch < 3; ++ch) c[ch] += em * kLedColours[std::size_t(p.led)][std::size_t(ch)];
                    }
                  } else {
                    for (int ch = 0; ch < 3; ++ch) c[ch] = look_.skirt[std::size_t(ch)] * bd.irradiance[i];
                  }
                } else if (p.kind == Prim::kBox) {
                  const float e = bd.irradiance[i] * (top ? 1.0f : 0.55f);
                  for (int ch = 0; ch < 3; ++ch) c[ch] = obj[ch] * e;
                } else {
                  const float e = p.e_top * (top ? 1.0f : 0.6f);
                  for (int ch = 0; ch < 3; ++ch) c[ch] = look_.pivot[std::size_t(ch)] * e;
                }
                for (int ch = 0; ch < 3; ++ch) acc[ch] += c[ch] * gain * vignette_[i];
              }
            if (misses == kSub * kSub) continue;
            // Misses see the table (its unblurred radiance at this pixel).
            for (int ch = 0; ch < 3; ++ch)
              radiance_[3 * i + ch] = (acc[ch] + float(misses) * radiance_bg[3 * i + ch]) / (kSub * kSub);
            my_drawn.push_back(i);
          }
        if (my_drawn.size() > drawn_before) touched[std::size_t(tj) * tx + ti] = 1;
      }
  };
  parallel(workers, draw_tiles);
  for (const auto& d : drawn) drawn_.insert(drawn_.end(), d.begin(), d.end());
  // Blur the tiles that were drawn on (and their neighbours, which the blur reaches) anew.
  if (!drawn_.empty()) {
    std::vector<char> near(tiles.size(), 0);
    for (int tj = 0; tj < ty; ++tj)
      for (int ti = 0; ti < tx; ++ti)
        if (touched[std::size_t(tj) * tx + ti])
          for (int j = std::max(0, tj - 1); j <= std::min(ty - 1, tj + 1); ++j)
            for (int i = std::max(0, ti - 1); i <= std::min(tx - 1, ti + 1); ++i) near[std::size_t(j) * tx + i] = 1;
    parallel(workers, [&](int worker) {
      for (int tj = 0; tj < ty; ++tj)
        for (int ti = worker * tx / workers; ti < (worker + 1) * tx / workers; ++ti)
          if (near[std::size_t(tj) * tx + ti]) {
            const int xa = ti * kTile, xb = std::min(width_, xa + kTile);
            const int ya = tj * kTile, yb = std::min(height_, ya + kTile);
            blur_rgb(radiance_, blur_tmp_, frame_, width_, height_, look_.blur_px, xa, ya, xb, yb);
          }
    });
  }
  // Sensor noise and quantisation.
  Image img;
  img.width = width_;
  img.height = height_;
  img.channels = 3;
  img.pixels.resize(std::size_t(width_) * height_ * 3);
  const std::size_t mask = noise_.size() - 1;
  float sd_of[260];
  for (int v = 0; v < 260; ++v)
    sd_of[v] = std::sqrt(look_.noise_floor * look_.noise_floor + look_.noise_shot * float(v));
  parallel(workers, [&](int worker) {
    for (int y = worker * height_ / workers; y < (worker + 1) * height_ / workers; ++y) {
      std::size_t off = splitmix(look_.seed ^ (std::uint64_t(s.frame_index) << 20) ^ std::uint64_t(y)) & mask;
      const float* in = &frame_[3 * std::size_t(y) * width_];
      std::uint8_t* out = img.row(y);
      for (int k = 0; k < 3 * width_; ++k) {
        const float v = in[k];
        const float sd = sd_of[std::clamp(int(v), 0, 259)];
        const float q = v + sd * noise_[(off + std::size_t(k)) & mask] + 0.5f;
        out[k] = std::uint8_t(std::clamp(q, 0.0f, 255.0f));
      }
    }
  });
  return img;
}

}  // namespace gs::render
