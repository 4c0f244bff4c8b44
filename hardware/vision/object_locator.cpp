// SPDX-License-Identifier: MIT
#include "hardware/vision/object_locator.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/error.h"

namespace gs::hardware::vision {
namespace {

constexpr double kChromaTol = 0.06;  // |chromaticity - the object's| per channel
constexpr int kMinSum = 90;          // b + g + r: darker pixels have no reliable colour

// The direction of the principal axis of points about `origin` (second moments), as an angle.
double principal_angle(const std::vector<cv::Point2d>& q, cv::Point2d origin) {
  double sxx = 0, syy = 0, sxy = 0;
  for (const auto& p : q) {
    const double x = p.x - origin.x, y = p.y - origin.y;
    sxx += x * x;
    syy += y * y;
    sxy += x * y;
  }
  return 0.5 * std::atan2(2 * sxy, sxx - syy);
}

}  // namespace

ObjectLocator::ObjectLocator(const TableCamera& camera, const ObjectModel& model) : camera_(camera), model_(model) {
  if (model.kind == gs::ObjectKind::none) throw Error("object locator: no object");
  if (!(model.length_m > 0 && model.width_m > 0))
    throw Error(
        "object locator: the object's length and width are needed (--scenario, or rig.toml's object_length_m "
        "and object_width_m)");
  const auto& rgb = camera.rig().object_rgb;
  const double sum = std::max(1, rgb[0] + rgb[1] + rgb[2]);
  chroma_ = {rgb[2] / sum, rgb[1] / sum, rgb[0] / sum};
  for (int c = 0; c < 3; ++c) chroma_f_[std::size_t(c)] = float(chroma_[std::size_t(c)]);
  const double s =
      camera.px_per_m({camera.table_width_m() / 2, camera.table_height_m() / 2}, camera.rig().object_height_m) / 2;
  min_pixels_ = std::max(10.0, 0.15 * model.length_m * model.width_m * s * s);
}

bool ObjectLocator::locate(const cv::Mat& bgr, const RobotDetector& det, ObjectPose& out) {
  const cv::Rect& roi = det.roi();
  // Near where it was last (the object moves slowly), else anywhere on the table.
  if (have_box_) {
    const int m = 48;
    cv::Rect win(last_box_.x - m, last_box_.y - m, last_box_.width + 2 * m, last_box_.height + 2 * m);
    win &= roi;
    win.x = roi.x + ((win.x - roi.x) & ~1);  // even offsets from the detector's region
    win.y = roi.y + ((win.y - roi.y) & ~1);
    win.width &= ~1;
    win.height &= ~1;
    if (win.width >= 8 && win.height >= 8 && locate_in(bgr, win, det, out)) return true;
  }
  have_box_ = false;
  return locate_in(bgr, roi, det, out);
}

bool ObjectLocator::locate_in(const cv::Mat& bgr, const cv::Rect& win, const RobotDetector& det, ObjectPose& out) {
  const cv::Rect& roi = det.roi();
  const cv::Mat& gray = det.gray();
  cv::Mat half;
  cv::resize(bgr(win), half, cv::Size(win.width / 2, win.height / 2), 0, 0, cv::INTER_AREA);
  cv::Mat mask(half.size(), CV_8U);
  for (int y = 0; y < half.rows; ++y) {
    const auto* p = half.ptr<cv::Vec3b>(y);
    auto* m = mask.ptr<std::uint8_t>(y);
    for (int x = 0; x < half.cols; ++x) {
      const int s = p[x][0] + p[x][1] + p[x][2];
      bool in = s >= kMinSum;
      const float tol = float(kChromaTol) * float(s);
      for (int c = 0; c < 3 && in; ++c) in = std::abs(float(p[x][c]) - chroma_f_[std::size_t(c)] * float(s)) < tol;
      m[x] = in ? 255 : 0;
    }
  }
  cv::morphologyEx(mask, mask, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3)));
  cv::Mat labels, stats, cents;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, cents, 8, CV_32S);
  int best = 0, best_area = 0;
  for (int i = 1; i < n; ++i)
    if (stats.at<int>(i, cv::CC_STAT_AREA) > best_area) best_area = stats.at<int>(i, cv::CC_STAT_AREA), best = i;
  if (best == 0 || best_area < min_pixels_) return false;
  cv::Mat blob = labels == best;
  last_box_ =
      cv::Rect(win.x + 2 * stats.at<int>(best, cv::CC_STAT_LEFT), win.y + 2 * stats.at<int>(best, cv::CC_STAT_TOP),
               2 * stats.at<int>(best, cv::CC_STAT_WIDTH), 2 * stats.at<int>(best, cv::CC_STAT_HEIGHT));
  have_box_ = true;

  // All the blob's pixels at mid-height (full-resolution pixel centres), for the first pose.
  std::vector<cv::Point2d> px;
  const int step = best_area > 8000 ? 3 : best_area > 2000 ? 2 : 1;
  for (int y = 0; y < blob.rows; y += step) {
    const auto* b = blob.ptr<std::uint8_t>(y);
    for (int x = 0; x < blob.cols; x += step)
      if (b[x]) px.push_back({win.x + 2 * x + 0.5, win.y + 2 * y + 0.5});
  }
  const double h = camera_.rig().object_height_m;
  const auto mid = camera_.to_table(px, h / 2);
  const cv::Point2d pivot(model_.pivot_x_m, model_.pivot_y_m);
  const bool door = model_.kind == gs::ObjectKind::door;
  cv::Point2d c(0, 0);
  for (const auto& q : mid) c += q;
  c *= 1.0 / double(mid.size());
  double theta;
  if (door) {
    theta = principal_angle(mid, pivot);
    if (std::cos(theta) * (c.x - pivot.x) + std::sin(theta) * (c.y - pivot.y) < 0) theta += CV_PI;
  } else {
    theta = principal_angle(mid, c);
  }
  // The centre along the axis (rectangle): the midpoint of the extent at mid-height.
  auto along_centre = [&](double th, cv::Point2d through) {
    const cv::Point2d a(std::cos(th), std::sin(th));
    std::vector<double> t;
    t.reserve(mid.size());
    for (const auto& q : mid) t.push_back((q - through).dot(a));
    std::sort(t.begin(), t.end());
    const double lo = t[t.size() / 100], hi = t[t.size() - 1 - t.size() / 100];
    return through + a * (0.5 * (lo + hi));
  };
  if (door) c = pivot + cv::Point2d(std::cos(theta), std::sin(theta)) * (model_.length_m / 2);
  else c = along_centre(theta, c);

  // The long edges: the blob's outline at full resolution.
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(blob, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  std::vector<cv::Point2d> edge;
  for (const auto& ct : contours)
    for (const auto& p : ct) edge.push_back({win.x + 2 * p.x + 0.5, win.y + 2 * p.y + 0.5});
  const auto e_mid = camera_.to_table(edge, h / 2);
  const auto e_top = camera_.to_table(edge, h);
  const auto e_foot = camera_.to_table(edge, 0);
  const bool parallax = camera_.corrects_parallax();
  const cv::Point2d nadir(camera_.centre_m().x, camera_.centre_m().y);
  // The outline runs through the blob's outer pixels, half a half-resolution pixel inside.
  const double inset = 1.0 / camera_.px_per_m(c, h);
  for (int pass = 0; pass < 2; ++pass) {
    const cv::Point2d a(std::cos(theta), std::sin(theta)), nrm(-a.y, a.x);
    std::vector<cv::Point2d> axis_pts;
    for (std::size_t i = 0; i < edge.size(); ++i) {
      const cv::Point2d m = e_mid[i] - c;
      const double along = m.dot(a), perp = m.dot(nrm);
      if (std::abs(along) > model_.length_m / 2 - model_.width_m || !std::isfinite(perp)) continue;
      const double s = perp >= 0 ? 1.0 : -1.0;
      cv::Point2d p = e_foot[i];
      if (parallax) {
        const cv::Point2d on_axis = c + a * along;
        const bool far = (on_axis - nadir).dot(nrm) * s > 0;
        if (far) {
          p = e_top[i];
        } else {
          // The near foot is hidden where a robot stands against it: robot-dark just outside.
          const auto o = camera_.to_image({e_foot[i] + nrm * (s * 0.006)}, 0)[0];
          const int ox = int(std::lround(o.x)) - roi.x, oy = int(std::lround(o.y)) - roi.y;
          if (ox < 0 || oy < 0 || ox >= gray.cols || oy >= gray.rows) continue;
          if (gray.at<std::uint8_t>(oy, ox) < 0.5 * det.background_at(ox, oy)) continue;
        }
      }
      axis_pts.push_back(p - nrm * (s * (model_.width_m / 2 - inset)));
    }
    if (axis_pts.size() < 10) break;
    if (door) {
      theta = principal_angle(axis_pts, pivot);
      cv::Point2d mean(0, 0);
      for (const auto& q : axis_pts) mean += q;
      if (std::cos(theta) * (mean.x - pivot.x) + std::sin(theta) * (mean.y - pivot.y) < 0) theta += CV_PI;
      c = pivot + cv::Point2d(std::cos(theta), std::sin(theta)) * (model_.length_m / 2);
    } else {
      cv::Point2d mean(0, 0);
      for (const auto& q : axis_pts) mean += q;
      mean *= 1.0 / double(axis_pts.size());
      theta = principal_angle(axis_pts, mean);
      c = along_centre(theta, mean);
    }
  }
  // A rectangle's axis has no sign: the angle nearest the previous one.
  if (!door && have_prev_) {
    while (theta - prev_theta_ > CV_PI / 2) theta -= CV_PI;
    while (theta - prev_theta_ < -CV_PI / 2) theta += CV_PI;
  }
  if (door) theta = std::remainder(theta, 2 * CV_PI);
  prev_theta_ = theta;
  have_prev_ = true;
  out = {c.x, c.y, theta, best_area};
  return true;
}

std::vector<cv::Point> ObjectLocator::outline_px(const ObjectPose& p) const {
  const cv::Point2d a(std::cos(p.theta_rad), std::sin(p.theta_rad)), n(-a.y, a.x);
  const double l = model_.length_m / 2, w = model_.width_m / 2;
  const cv::Point2d c(p.x_m, p.y_m);
  const auto q = camera_.to_image({c + a * l + n * w, c - a * l + n * w, c - a * l - n * w, c + a * l - n * w},
                                  camera_.rig().object_height_m);
  std::vector<cv::Point> out;
  for (const auto& v : q) out.push_back({int(std::lround(v.x)), int(std::lround(v.y))});
  return out;
}

}  // namespace gs::hardware::vision
