// SPDX-License-Identifier: MIT
#include "hardware/vision/robot_detector.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/error.h"

namespace gs::hardware::vision {
namespace {

constexpr int kGridCell = 32;  // radius grid, ROI pixels
constexpr double kBand = 1.0;  // thinned edges: one pixel across an outline
constexpr int kBgScale = 8;    // the background is estimated at 1/8 resolution

}  // namespace

RobotDetector::RobotDetector(const TableCamera& camera, const DetectorOptions& o)
    : camera_(camera), opt_(o), polarity_(o.polarity) {
  const auto& rig = camera.rig();
  if (rig.image_width_px <= 0 || rig.image_height_px <= 0)
    throw Error("detector: the camera's image size is unknown (camera.image_size_px, or the video's)");
  const double w = camera.table_width_m(), h = camera.table_height_m(), z = rig.robot_height_m;
  radius_px_ = o.robot_radius_m * camera.px_per_m({w / 2, h / 2}, z);
  if (!(radius_px_ >= 3))
    throw Error("detector: a robot is " + std::to_string(2 * radius_px_).substr(0, 4) +
                " px across in this camera: at least 6 px are needed");
  // The table's image, with a robot's radius to spare, is the region searched.
  std::vector<cv::Point2d> outline;
  const double m = o.robot_radius_m;
  for (int i = 0; i <= 40; ++i) {  // along the edges, so lens distortion bends the outline
    const double s = i / 40.0;
    outline.push_back({-m + s * (w + 2 * m), -m});
  }
  for (int i = 0; i <= 40; ++i) outline.push_back({w + m, -m + i / 40.0 * (h + 2 * m)});
  for (int i = 0; i <= 40; ++i) outline.push_back({w + m - i / 40.0 * (w + 2 * m), h + m});
  for (int i = 0; i <= 40; ++i) outline.push_back({-m, h + m - i / 40.0 * (h + 2 * m)});
  std::vector<cv::Point2d> px = camera.to_image(outline, z);
  std::vector<cv::Point> poly;
  for (const auto& p : px)
    poly.push_back(
        {int(std::clamp(std::lround(p.x), -100000L, 100000L)), int(std::clamp(std::lround(p.y), -100000L, 100000L))});
  const cv::Rect image(0, 0, rig.image_width_px, rig.image_height_px);
  roi_ = cv::boundingRect(poly) & image;
  // Even offsets and size, for the half-resolution vote map.
  roi_.x &= ~1;
  roi_.y &= ~1;
  roi_.width = std::min(image.width - roi_.x, (roi_.width + 3) & ~1);
  roi_.height = std::min(image.height - roi_.y, (roi_.height + 3) & ~1);
  roi_.width &= ~1;
  roi_.height &= ~1;
  if (roi_.width < 16 || roi_.height < 16) throw Error("detector: the table is not in the camera's view");
  table_mask_ = cv::Mat::zeros(roi_.size(), CV_8U);
  for (auto& p : poly) p -= roi_.tl();
  cv::fillPoly(table_mask_, std::vector<std::vector<cv::Point>>{poly}, cv::Scalar(255));
  // Radius per grid cell, from the camera at the robots' height.
  const int gw = (roi_.width + kGridCell - 1) / kGridCell, gh = (roi_.height + kGridCell - 1) / kGridCell;
  radius_grid_ = cv::Mat(gh, gw, CV_32F, cv::Scalar(float(radius_px_)));
  parallax_grid_ = cv::Mat(gh, gw, CV_32FC2, cv::Scalar(0, 0));
  std::vector<cv::Point2d> centres;
  for (int j = 0; j < gh; ++j)
    for (int i = 0; i < gw; ++i) centres.push_back({roi_.x + (i + 0.5) * kGridCell, roi_.y + (j + 0.5) * kGridCell});
  const auto on_table = camera.to_table(centres, z);
  for (int j = 0; j < gh; ++j)
    for (int i = 0; i < gw; ++i) {
      const auto& p = on_table[std::size_t(j * gw + i)];
      if (std::isnan(p.x)) continue;
      const double r = o.robot_radius_m * camera.px_per_m(p, z);
      if (std::isfinite(r) && r > 1) radius_grid_.at<float>(j, i) = float(r);
      const auto top = camera.to_image({p}, z)[0], foot = camera.to_image({p}, 0)[0];
      if (std::isfinite(top.x) && std::isfinite(foot.x))
        parallax_grid_.at<cv::Vec2f>(j, i) = {float(foot.x - top.x), float(foot.y - top.y)};
    }
  cell_px_ = std::max(2.0, radius_px_ / 2);
  grid_w_ = int(roi_.width / cell_px_) + 1;
  grid_h_ = int(roi_.height / cell_px_) + 1;
  full_votes_ = 2 * CV_PI * radius_px_ * kBand;
}

cv::Point2d RobotDetector::local_parallax(double x, double y) const {
  const int i = std::clamp(int(x / kGridCell), 0, parallax_grid_.cols - 1);
  const int j = std::clamp(int(y / kGridCell), 0, parallax_grid_.rows - 1);
  const auto v = parallax_grid_.at<cv::Vec2f>(j, i);
  return {v[0], v[1]};
}

double RobotDetector::local_radius(double x, double y) const {
  const int i = std::clamp(int(x / kGridCell), 0, radius_grid_.cols - 1);
  const int j = std::clamp(int(y / kGridCell), 0, radius_grid_.rows - 1);
  return radius_grid_.at<float>(j, i);
}

void RobotDetector::estimate_background() {
  // Dark robots: the table is the brightest thing around, so a max filter over ~3 diameters
  // removes the robots (and the thin object), then a blur smooths it. Light robots: a min filter.
  cv::Mat small;
  cv::resize(gray_, small, cv::Size(std::max(1, gray_.cols / kBgScale), std::max(1, gray_.rows / kBgScale)), 0, 0,
             cv::INTER_AREA);
  const int k = std::max(3, int(std::lround(6 * radius_px_ / kBgScale)) | 1);
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(k, k));
  if (polarity_ == RobotPolarity::light) cv::erode(small, small, kernel);
  else cv::dilate(small, small, kernel);
  cv::GaussianBlur(small, bg_small_, cv::Size(), k / 2.0);
  cv::max(bg_small_, 8, bg_small_);  // a black frame must not divide by zero
}

std::uint8_t RobotDetector::background_at(int x, int y) const {
  return bg_small_.at<std::uint8_t>(std::clamp(y / kBgScale, 0, bg_small_.rows - 1),
                                    std::clamp(x / kBgScale, 0, bg_small_.cols - 1));
}

void RobotDetector::collect_votes(const cv::Mat& bgr) {
  cv::Sobel(gray_, dx_, CV_16S, 1, 0, 3);
  cv::Sobel(gray_, dy_, CV_16S, 0, 1, 3);
  votes_.clear();
  const double sign = polarity_ == RobotPolarity::light ? -1.0 : 1.0;  // gradient points away from the robot
  const int w = gray_.cols, h = gray_.rows;
  // An edge pixel: |dx| + |dy| (3x3 Sobel: 4 x the step) over 4 c B, B the table's brightness.
  int thr_of[256];
  for (int b = 0; b < 256; ++b) thr_of[b] = int(std::lround(4 * opt_.edge_contrast * b));
  static const int kDx[8] = {1, 1, 0, -1, -1, -1, 0, 1}, kDy[8] = {0, 1, 1, 1, 0, -1, -1, -1};
  // B is smooth: the 1/8-resolution estimate, nearest, expanded along each row.
  std::vector<std::uint8_t> b_full(static_cast<std::size_t>(w), 0);
  for (int y = 1; y < h - 1; ++y) {
    const auto* gx_row = dx_.ptr<std::int16_t>(y);
    const auto* gy_row = dy_.ptr<std::int16_t>(y);
    const auto* b_small = bg_small_.ptr<std::uint8_t>(std::min(y / kBgScale, bg_small_.rows - 1));
    for (int x = 0; x < w; ++x) b_full[std::size_t(x)] = b_small[std::min(x / kBgScale, bg_small_.cols - 1)];
    const auto* b_row = b_full.data();
    const auto* m_row = table_mask_.ptr<std::uint8_t>(y);
    for (int x = 1; x < w - 1; ++x) {
      const int gxi = gx_row[x], gyi = gy_row[x];
      const int m0 = std::abs(gxi) + std::abs(gyi);
      if (m0 <= thr_of[b_row[x]] || !m_row[x]) continue;
      // Thin edges (Canny's non-maximum suppression along the gradient) at their sub-pixel step,
      // so that an edge's position does not depend on how much of its blurred band passes.
      const double gx = gxi, gy = gyi;
      // The gradient's octant without atan2: compare with tan(22.5 deg) and tan(67.5 deg).
      const int ax = std::abs(gxi), ay = std::abs(gyi);
      int sx, sy;
      if (ay * 5 < ax * 2) sx = 1, sy = 0;                // |angle| < 22 deg: horizontal
      else if (ax * 5 < ay * 2) sx = 0, sy = 1;           // vertical
      else sx = 1, sy = (gxi > 0) == (gyi > 0) ? 1 : -1;  // a diagonal
      if (sx == 0 && gyi < 0) sy = -1;
      if (sy == 0 && gxi < 0) sx = -1;
      if (sx != 0 && sy != 0 && gxi < 0) sx = -1, sy = -sy;
      (void)kDx;
      (void)kDy;
      auto mag_at = [&](int xx, int yy) {
        return std::abs(int(dx_.at<std::int16_t>(yy, xx))) + std::abs(int(dy_.at<std::int16_t>(yy, xx)));
      };
      const int mp = mag_at(x + sx, y + sy), mm = mag_at(x - sx, y - sy);
      if (m0 < mp || m0 <= mm) continue;
      const double denom = double(mm) - 2.0 * m0 + mp;
      const double off = denom < 0 ? std::clamp(0.5 * (mm - mp) / denom, -0.5, 0.5) : 0.0;
      const double ex = x + off * sx, ey = y + off * sy;
      const double g = std::sqrt(gx * gx + gy * gy);
      const double ux = sign * gx / g, uy = sign * gy / g;  // unit vector from the robot's side out
      const int rx = std::clamp(int(std::lround(ex - 2.5 * ux)), 0, w - 1);
      const int ry = std::clamp(int(std::lround(ey - 2.5 * uy)), 0, h - 1);
      const int tx = std::clamp(int(std::lround(ex + 2.5 * ux)), 0, w - 1);
      const int ty = std::clamp(int(std::lround(ey + 2.5 * uy)), 0, h - 1);
      const double b = b_row[x];
      const double robot = gray_.at<std::uint8_t>(ry, rx), table = gray_.at<std::uint8_t>(ty, tx);
      // The robot's side robot-dark, the other side clearly brighter (the table, or the shaded
      // table seen in the gap between packed robots) but not glaring (an LED).
      if (sign > 0) {
        if (robot > opt_.dark_ratio * b || table < robot + opt_.table_ratio * b || table > opt_.glare_ratio * b)
          continue;
      } else {
        if (robot < b / opt_.dark_ratio || table > robot - opt_.table_ratio * b || table < b / opt_.glare_ratio)
          continue;
      }
      const cv::Vec3b c = bgr.at<cv::Vec3b>(ty + roi_.y, tx + roi_.x);
      const int hi = std::max({c[0], c[1], c[2]}), lo = std::min({c[0], c[1], c[2]});
      if (hi > 0 && double(hi - lo) > opt_.max_chroma * hi) continue;  // LED light or the coloured object
      const double r = local_radius(ex, ey);
      votes_.push_back({float(ex - r * ux), float(ey - r * uy), float(ex), float(ey), float(ux), float(uy), 1.0f});
    }
  }
  // Half-resolution accumulator, bilinear splats; 3x3 sums as scores.
  acc_ = cv::Mat::zeros(roi_.height / 2, roi_.width / 2, CV_32F);
  for (const auto& v : votes_) {
    const float x = v.x * 0.5f - 0.5f, y = v.y * 0.5f - 0.5f;
    const int x0 = int(std::floor(x)), y0 = int(std::floor(y));
    if (x0 < 0 || y0 < 0 || x0 + 1 >= acc_.cols || y0 + 1 >= acc_.rows) continue;
    const float fx = x - x0, fy = y - y0;
    acc_.at<float>(y0, x0) += (1 - fx) * (1 - fy) * v.w;
    acc_.at<float>(y0, x0 + 1) += fx * (1 - fy) * v.w;
    acc_.at<float>(y0 + 1, x0) += (1 - fx) * fy * v.w;
    acc_.at<float>(y0 + 1, x0 + 1) += fx * fy * v.w;
  }
  cv::boxFilter(acc_, score_, CV_32F, cv::Size(3, 3), cv::Point(-1, -1), false);
  // Votes by cell, for the refinement.
  vote_grid_.assign(std::size_t(grid_w_) * grid_h_, {});
  for (int i = 0; i < int(votes_.size()); ++i) {
    const int cx = int(votes_[std::size_t(i)].x / cell_px_), cy = int(votes_[std::size_t(i)].y / cell_px_);
    if (cx < 0 || cy < 0 || cx >= grid_w_ || cy >= grid_h_) continue;
    vote_grid_[std::size_t(cy) * grid_w_ + cx].push_back(i);
  }
}

bool RobotDetector::refine(cv::Point2d start, RobotDetection& out) const {
  // The edge points that voted within 0.4 radii of the peak, and a least-squares circle through
  // them: centre (and radius, when the arc is long enough to fix it), Gauss-Newton. Seen
  // obliquely, a robot's side shows on the half that faces the camera, and there its outline
  // may be its foot instead of its top; the other half shows only the top's rim. So where the
  // parallax is over a pixel, only the edges whose normal points away from the foot are used,
  // when there are enough of them.
  const double r0 = local_radius(start.x, start.y);
  const double reach = 0.4 * r0;
  const cv::Point2d par = local_parallax(start.x, start.y);
  const double par_len = std::hypot(par.x, par.y);
  std::vector<cv::Point2f> e, far;
  const int c0x = int((start.x - reach) / cell_px_), c1x = int((start.x + reach) / cell_px_);
  const int c0y = int((start.y - reach) / cell_px_), c1y = int((start.y + reach) / cell_px_);
  for (int cy = std::max(0, c0y); cy <= std::min(grid_h_ - 1, c1y); ++cy)
    for (int cx = std::max(0, c0x); cx <= std::min(grid_w_ - 1, c1x); ++cx)
      for (int i : vote_grid_[std::size_t(cy) * grid_w_ + cx]) {
        const auto& v = votes_[std::size_t(i)];
        if ((v.x - start.x) * (v.x - start.x) + (v.y - start.y) * (v.y - start.y) > reach * reach) continue;
        e.push_back({v.ex, v.ey});
        if (par_len < 1.0 || v.nx * par.x + v.ny * par.y < -0.2 * par_len) far.push_back({v.ex, v.ey});
      }
  if (e.size() < 8) return false;
  if (far.size() >= 8) e.swap(far);
  double cx = start.x, cy = start.y, r = r0;
  for (int fit_radius = 1; fit_radius >= 0; --fit_radius) {
    cx = start.x;
    cy = start.y;
    r = r0;
    for (int it = 0; it < 8; ++it) {
      // Normal equations of sum (|p - c| - r)^2 over (cx, cy[, r]).
      double a[3][3] = {{0}}, b[3] = {0};
      for (const auto& p : e) {
        const double dx = cx - p.x, dy = cy - p.y, d = std::hypot(dx, dy);
        if (d < 1e-9) continue;
        const double j[3] = {dx / d, dy / d, -1.0};
        const double res = d - r;
        const int n = fit_radius ? 3 : 2;
        for (int u = 0; u < n; ++u) {
          b[u] -= j[u] * res;
          for (int v = 0; v < n; ++v) a[u][v] += j[u] * j[v];
        }
      }
      double step[3] = {0, 0, 0};
      if (fit_radius) {
        const cv::Matx33d m(a[0][0], a[0][1], a[0][2], a[1][0], a[1][1], a[1][2], a[2][0], a[2][1], a[2][2]);
        cv::Vec3d s;
        if (!cv::solve(m, cv::Vec3d(b[0], b[1], b[2]), s, cv::DECOMP_LU)) break;
        step[0] = s[0], step[1] = s[1], step[2] = s[2];
      } else {
        const double det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
        if (std::abs(det) < 1e-12) break;
        step[0] = (b[0] * a[1][1] - b[1] * a[0][1]) / det;
        step[1] = (a[0][0] * b[1] - a[1][0] * b[0]) / det;
      }
      cx += step[0];
      cy += step[1];
      r += step[2];
      if (std::abs(step[0]) + std::abs(step[1]) + std::abs(step[2]) < 1e-3) break;
    }
    const bool ok = std::isfinite(cx) && std::isfinite(cy) && std::hypot(cx - start.x, cy - start.y) < 0.5 * r0;
    if (ok && (!fit_radius || std::abs(r - r0) < 0.15 * r0)) break;  // else: again with the radius fixed
    if (!fit_radius && !ok) return false;
  }
  out.px = {cx + roi_.x, cy + roi_.y};
  out.radius_px = r;
  return true;
}

void RobotDetector::first_pass(const cv::Mat& bgr) {
  estimate_background();
  collect_votes(bgr);
  // Peaks: local maxima of the 3x3 sums over a 5x5 neighbourhood (10 px at full resolution).
  cv::Mat dil, peaks, strong;
  cv::dilate(score_, dil, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(5, 5)));
  cv::compare(score_, dil, peaks, cv::CMP_GE);
  cv::compare(score_, opt_.min_score * full_votes_, strong, cv::CMP_GE);
  cv::bitwise_and(peaks, strong, peaks);
  std::vector<cv::Point> cand;
  cv::findNonZero(peaks, cand);
  std::sort(cand.begin(), cand.end(),
            [&](const cv::Point& a, const cv::Point& b) { return score_.at<float>(a) > score_.at<float>(b); });
  accepted_.clear();
  for (const auto& c : cand) {
    const cv::Point2d p(2 * c.x + 1.0, 2 * c.y + 1.0);  // the cell's centre in ROI pixels
    const double r = local_radius(p.x, p.y);
    if (near_accepted({p.x + roi_.x, p.y + roi_.y}, 1.5 * r)) continue;
    RobotDetection d;
    if (!refine(p, d)) continue;
    if (near_accepted(d.px, 1.5 * r)) continue;  // the refinement moved it onto an accepted one
    d.score = score_.at<float>(c) / full_votes_;
    accepted_.push_back(d);
  }
}

void RobotDetector::detect(const cv::Mat& bgr, std::vector<RobotDetection>& out) {
  const auto& rig = camera_.rig();
  if (bgr.type() != CV_8UC3 || bgr.cols != rig.image_width_px || bgr.rows != rig.image_height_px)
    throw Error("detector: expected a " + std::to_string(rig.image_width_px) + "x" +
                std::to_string(rig.image_height_px) + " colour frame");
  cv::cvtColor(bgr(roi_), gray_, cv::COLOR_BGR2GRAY);
  if (polarity_ == RobotPolarity::automatic) {
    // Decided once, on the first frame: the polarity under which more robots show clearly
    // (at least half an outline), dark on a tie.
    auto clear = [&] {
      return std::count_if(accepted_.begin(), accepted_.end(), [](const RobotDetection& d) { return d.score >= 0.5; });
    };
    polarity_ = RobotPolarity::light;
    first_pass(bgr);
    const auto n_light = clear();
    polarity_ = RobotPolarity::dark;
    first_pass(bgr);
    if (n_light > clear()) {
      polarity_ = RobotPolarity::light;
      first_pass(bgr);
    }
  } else {
    first_pass(bgr);
  }
  complete_packs();
  out = accepted_;
}

bool RobotDetector::near_accepted(cv::Point2d px, double dist) const {
  for (const auto& a : accepted_)
    if (std::hypot(a.px.x - px.x, a.px.y - px.y) < dist) return true;
  return false;
}

bool RobotDetector::best_peak(cv::Point2d q, double reach, double min_score, cv::Point2d& at, double& score) const {
  const int x0 = std::max(0, int((q.x - reach) / 2)), x1 = std::min(score_.cols - 1, int((q.x + reach) / 2));
  const int y0 = std::max(0, int((q.y - reach) / 2)), y1 = std::min(score_.rows - 1, int((q.y + reach) / 2));
  float best = 0;
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const float s = score_.at<float>(y, x);
      const double ddx = 2 * x + 1 - q.x, ddy = 2 * y + 1 - q.y;
      if (s > best && ddx * ddx + ddy * ddy <= reach * reach) {
        best = s;
        at = {2 * x + 1.0, 2 * y + 1.0};
      }
    }
  score = best / full_votes_;
  return best > 0 && score >= min_score;
}

void RobotDetector::complete_packs() {
  // Explaining the dark away: inside a tight pack the outlines of the inner robots may be too
  // short to pass min_score. Robot-dark pixels that no accepted robot covers, in a blob the
  // size of a robot's top, are a robot the first pass missed: the best vote peak there is
  // accepted at the lower second-chance score. Half resolution.
  cv::Mat gray_h, bg_h, dark;
  cv::resize(gray_, gray_h, cv::Size(gray_.cols / 2, gray_.rows / 2), 0, 0, cv::INTER_AREA);
  cv::resize(bg_small_, bg_h, gray_h.size(), 0, 0, cv::INTER_LINEAR);
  cv::Mat thr;
  bg_h.convertTo(thr, CV_8U, opt_.dark_ratio);
  cv::compare(gray_h, thr, dark, cv::CMP_LT);
  if (table_mask_h_.empty()) cv::resize(table_mask_, table_mask_h_, gray_h.size(), 0, 0, cv::INTER_NEAREST);
  cv::bitwise_and(dark, table_mask_h_, dark);
  for (const auto& a : accepted_) {
    const cv::Point2d c((a.px.x - roi_.x - 0.5) / 2, (a.px.y - roi_.y - 0.5) / 2);
    cv::circle(dark, cv::Point(int(std::lround(c.x * 16)), int(std::lround(c.y * 16))),
               int(std::lround((local_radius(c.x * 2, c.y * 2) + 1.5) / 2 * 16)), cv::Scalar(0), cv::FILLED, cv::LINE_8,
               4);
  }
  const int k = std::max(3, int(std::lround(0.45 * radius_px_)) | 1);  // 0.45 R radius at half scale
  cv::erode(dark, dark, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(k, k)));
  cv::Mat labels, stats, cents;
  const int n = cv::connectedComponentsWithStats(dark, labels, stats, cents, 8, CV_32S);
  for (int i = 1; i < n; ++i) {
    const cv::Point2d c(2 * cents.at<double>(i, 0) + 0.5, 2 * cents.at<double>(i, 1) + 0.5);  // ROI px
    const double r = local_radius(c.x, c.y);
    cv::Point2d at;
    double score = 0;
    if (!best_peak(c, 0.7 * r, opt_.second_chance_score, at, score)) continue;
    if (near_accepted({at.x + roi_.x, at.y + roi_.y}, 1.5 * r)) continue;
    RobotDetection d;
    if (!refine(at, d) || near_accepted(d.px, 1.5 * r)) continue;
    d.score = score;
    accepted_.push_back(d);
  }
}

int RobotDetector::detect_near(const std::vector<cv::Point2d>& near, double radius_px,
                               std::vector<RobotDetection>& out) {
  int found = 0;
  for (const auto& q : near) {
    cv::Point2d at;
    double score = 0;
    if (!best_peak({q.x - roi_.x, q.y - roi_.y}, radius_px, opt_.second_chance_score, at, score)) continue;
    const double r = local_radius(at.x, at.y);
    RobotDetection d;
    if (!refine(at, d) || near_accepted(d.px, 1.5 * r)) continue;
    d.score = score;
    accepted_.push_back(d);
    out.push_back(d);
    ++found;
  }
  return found;
}

}  // namespace gs::hardware::vision
