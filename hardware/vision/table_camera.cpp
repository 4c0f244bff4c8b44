// SPDX-License-Identifier: MIT
#include "hardware/vision/table_camera.h"

#include <fmt/format.h>

#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "core/error.h"

namespace gs::hardware::vision {
namespace {

// Iterate the inverse distortion to convergence: the default 5 iterations leave pixels of error
// near the corners of a strongly distorted lens.
const cv::TermCriteria kUndistort(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 40, 1e-12);

}  // namespace

TableCamera::TableCamera(const CameraRig& c, double w, double h) : rig_(c), w_(w), h_(h) {
  if (!c.present) throw Error("camera: the rig.toml has no [camera] table (the table's corners in the image)");
  const std::vector<cv::Point2d> table = {{0, 0}, {w, 0}, {w, h}, {0, h}};
  std::vector<cv::Point2d> corners;
  for (const auto& p : c.table_corners_px) corners.push_back({p[0], p[1]});
  const cv::Mat ht = cv::findHomography(table, corners, 0);  // 4 points: the exact homography
  if (ht.empty() || std::abs(cv::determinant(ht)) < 1e-12) throw Error("camera: the table corners give no homography");
  h_table_to_img_ = cv::Matx33d(ht);
  h_img_to_table_ = h_table_to_img_.inv();
  pinhole_ = c.has_intrinsics;
  if (!pinhole_) return;
  k_ = cv::Matx33d(c.fx_px, 0, c.cx_px, 0, c.fy_px, c.cy_px, 0, 0, 1);
  dist_.assign(c.dist.begin(), c.dist.end());
  std::vector<cv::Point3d> obj = {{0, 0, 0}, {w, 0, 0}, {w, h, 0}, {0, h, 0}};
  std::vector<cv::Point2d> img;
  for (const auto& p : c.table_corners_px) img.push_back({p[0], p[1]});
  // The planar pose: OpenCV's iterative solver starts from the plane's homography and refines by
  // Levenberg-Marquardt. (IPPE, the planar method, returned a mirrored pose 993 px off for a
  // camera straight above the table's centre in OpenCV 4.6.)
  cv::Mat rvec, tvec;
  if (!cv::solvePnP(obj, img, k_, dist_, rvec, tvec, false, cv::SOLVEPNP_ITERATIVE))
    throw Error("camera: no camera pose fits the table corners and the intrinsics");
  cv::Rodrigues(rvec, r_);
  t_ = cv::Vec3d(tvec);
  const cv::Vec3d centre = -(r_.t() * t_);
  centre_ = {centre[0], centre[1], centre[2]};
  if (!(centre_.z > 0))
    throw Error(
        fmt::format("camera: the corners and intrinsics put the camera {:.3f} m below the table (check the "
                    "corners' order: SW, SE, NE, NW)",
                    -centre_.z));
}

std::vector<cv::Point2d> TableCamera::to_table(const std::vector<cv::Point2d>& px, double z) const {
  std::vector<cv::Point2d> out;
  if (px.empty()) return out;
  if (!pinhole_) {
    cv::perspectiveTransform(px, out, cv::Mat(h_img_to_table_));
    return out;
  }
  std::vector<cv::Point2d> norm;
  cv::undistortPoints(px, norm, k_, dist_, cv::noArray(), cv::noArray(), kUndistort);
  out.resize(px.size());
  const cv::Matx33d rt = r_.t();
  for (std::size_t i = 0; i < norm.size(); ++i) {
    const cv::Vec3d d = rt * cv::Vec3d(norm[i].x, norm[i].y, 1.0);
    if (!(d[2] < 0)) {
      out[i] = {std::nan(""), std::nan("")};
      continue;
    }
    const double s = (z - centre_.z) / d[2];
    out[i] = {centre_.x + s * d[0], centre_.y + s * d[1]};
  }
  return out;
}

std::vector<cv::Point2d> TableCamera::to_image(const std::vector<cv::Point2d>& pts, double z) const {
  std::vector<cv::Point2d> out;
  if (pts.empty()) return out;
  if (!pinhole_) {
    cv::perspectiveTransform(pts, out, cv::Mat(h_table_to_img_));
    return out;
  }
  std::vector<cv::Point3d> p3;
  for (const auto& p : pts) p3.push_back({p.x, p.y, z});
  cv::Vec3d rvec;
  cv::Rodrigues(r_, rvec);
  cv::projectPoints(p3, rvec, t_, k_, dist_, out);
  return out;
}

double TableCamera::px_per_m(cv::Point2d p, double z) const {
  const double d = 0.01;
  const auto q = to_image({p, {p.x + d, p.y}, {p.x, p.y + d}}, z);
  const double ax = std::hypot(q[1].x - q[0].x, q[1].y - q[0].y), ay = std::hypot(q[2].x - q[0].x, q[2].y - q[0].y);
  return std::sqrt(ax * ay) / d;
}

std::vector<cv::Point> TableCamera::table_outline_px() const {
  std::vector<cv::Point> out;
  for (const auto& p : rig_.table_corners_px) out.push_back({int(std::lround(p[0])), int(std::lround(p[1]))});
  return out;
}

}  // namespace gs::hardware::vision
