// SPDX-License-Identifier: MIT
#include "render/camera_model.h"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <cmath>

#include "core/error.h"

namespace gs::render {
namespace {

using Mat3 = Eigen::Matrix3d;
using Vec3 = Eigen::Vector3d;

Mat3 to_mat(const std::array<double, 9>& a) {
  Mat3 m;
  for (int i = 0; i < 9; ++i) m(i / 3, i % 3) = a[std::size_t(i)];
  return m;
}
std::array<double, 9> to_array(const Mat3& m) {
  std::array<double, 9> a{};
  for (int i = 0; i < 9; ++i) a[std::size_t(i)] = m(i / 3, i % 3);
  return a;
}

// The homography taking src[i] to dst[i] (4 point pairs, h33 = 1), by the direct linear
// transform. Throws when the points are degenerate.
Mat3 homography4(const std::array<std::array<double, 2>, 4>& src, const std::array<std::array<double, 2>, 4>& dst) {
  Eigen::Matrix<double, 8, 8> a;
  Eigen::Matrix<double, 8, 1> b;
  for (int i = 0; i < 4; ++i) {
    const double x = src[i][0], y = src[i][1], u = dst[i][0], v = dst[i][1];
    a.row(2 * i) << x, y, 1, 0, 0, 0, -u * x, -u * y;
    a.row(2 * i + 1) << 0, 0, 0, x, y, 1, -v * x, -v * y;
    b(2 * i) = u;
    b(2 * i + 1) = v;
  }
  Eigen::FullPivLU<Eigen::Matrix<double, 8, 8>> lu(a);
  if (lu.rank() < 8) throw Error("camera: the table corners give no homography (degenerate corners)");
  const Eigen::Matrix<double, 8, 1> h = lu.solve(b);
  Mat3 m;
  m << h(0), h(1), h(2), h(3), h(4), h(5), h(6), h(7), 1.0;
  return m;
}

Mat3 rot_x(double a) {
  Mat3 m;
  m << 1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a);
  return m;
}
Mat3 rot_z(double a) {
  Mat3 m;
  m << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
  return m;
}

}  // namespace

CameraModel::CameraModel(const CameraRig& c, double w, double h) {
  if (!c.present) throw Error("camera: the rig has no [camera] table");
  const std::array<std::array<double, 2>, 4> table = {{{0, 0}, {w, 0}, {w, h}, {0, h}}};
  pinhole_ = c.has_intrinsics;
  if (!pinhole_) {
    const Mat3 hm = homography4(table, c.table_corners_px);
    h_ = to_array(hm);
    h_inv_ = to_array(hm.inverse());
    return;
  }
  fx_ = c.fx_px;
  fy_ = c.fy_px;
  cx_ = c.cx_px;
  cy_ = c.cy_px;
  dist_ = c.dist;
  // The plane's homography in normalised coordinates is lambda [r1 r2 t] (table z = 0).
  std::array<std::array<double, 2>, 4> norm{};
  for (int i = 0; i < 4; ++i) undistort(c.table_corners_px[i][0], c.table_corners_px[i][1], norm[i][0], norm[i][1]);
  const Mat3 hn = homography4(table, norm);
  double lambda = 2.0 / (hn.col(0).norm() + hn.col(1).norm());
  if (hn(2, 2) * lambda < 0) lambda = -lambda;  // the table in front of the camera
  const Vec3 r1 = lambda * hn.col(0), r2 = lambda * hn.col(1);
  Mat3 r;
  r.col(0) = r1;
  r.col(1) = r2;
  r.col(2) = r1.cross(r2);
  Eigen::JacobiSVD<Mat3> svd(r, Eigen::ComputeFullU | Eigen::ComputeFullV);
  r = svd.matrixU() * svd.matrixV().transpose();
  const Vec3 t = lambda * hn.col(2);
  const Vec3 centre = -r.transpose() * t;
  if (!(centre.z() > 0))
    throw Error(
        fmt::format("camera: the corners put the camera {:.3f} m below the table plane (check their order: "
                    "SW, SE, NE, NW)",
                    -centre.z()));
  r_ = to_array(r);
  t_ = {t.x(), t.y(), t.z()};
  centre_ = {centre.x(), centre.y(), centre.z()};
}

void CameraModel::undistort(double u, double v, double& xn, double& yn) const {
  const double x0 = (u - cx_) / fx_, y0 = (v - cy_) / fy_;
  const auto& k = dist_;
  double x = x0, y = y0;
  for (int it = 0; it < 40; ++it) {
    const double r2 = x * x + y * y;
    const double radial = 1 + r2 * (k[0] + r2 * (k[1] + r2 * k[4]));
    const double dx = 2 * k[2] * x * y + k[3] * (r2 + 2 * x * x);
    const double dy = k[2] * (r2 + 2 * y * y) + 2 * k[3] * x * y;
    const double nx = (x0 - dx) / radial, ny = (y0 - dy) / radial;
    const double change = std::abs(nx - x) + std::abs(ny - y);
    x = nx;
    y = ny;
    if (change < 1e-14) break;
  }
  xn = x;
  yn = y;
}

Pixel CameraModel::distort(double x, double y) const {
  const auto& k = dist_;
  const double r2 = x * x + y * y;
  const double radial = 1 + r2 * (k[0] + r2 * (k[1] + r2 * k[4]));
  const double xd = x * radial + 2 * k[2] * x * y + k[3] * (r2 + 2 * x * x);
  const double yd = y * radial + k[2] * (r2 + 2 * y * y) + 2 * k[3] * x * y;
  return {fx_ * xd + cx_, fy_ * yd + cy_};
}

Pixel CameraModel::project(double x, double y, double z) const {
  if (!pinhole_) {
    const auto& m = h_;
    const double w = m[6] * x + m[7] * y + m[8];
    return {(m[0] * x + m[1] * y + m[2]) / w, (m[3] * x + m[4] * y + m[5]) / w};
  }
  const auto& r = r_;
  const double xc = r[0] * x + r[1] * y + r[2] * z + t_[0];
  const double yc = r[3] * x + r[4] * y + r[5] * z + t_[1];
  const double zc = r[6] * x + r[7] * y + r[8] * z + t_[2];
  if (!(zc > 0)) return {std::nan(""), std::nan("")};
  return distort(xc / zc, yc / zc);
}

bool CameraModel::footprint(double u, double v, TablePoint& p0, TablePoint& g) const {
  if (!pinhole_) {
    const auto& m = h_inv_;
    const double w = m[6] * u + m[7] * v + m[8];
    if (w == 0) return false;
    p0 = {(m[0] * u + m[1] * v + m[2]) / w, (m[3] * u + m[4] * v + m[5]) / w};
    g = {0, 0};
    return true;
  }
  double xn, yn;
  undistort(u, v, xn, yn);
  const auto& r = r_;  // world direction = R^T (xn, yn, 1)
  const double dx = r[0] * xn + r[3] * yn + r[6];
  const double dy = r[1] * xn + r[4] * yn + r[7];
  const double dz = r[2] * xn + r[5] * yn + r[8];
  if (!(dz < 0)) return false;
  const double s0 = -centre_[2] / dz;
  p0 = {centre_[0] + s0 * dx, centre_[1] + s0 * dy};
  g = {dx / dz, dy / dz};
  return true;
}

bool CameraModel::table_point(double u, double v, double z, TablePoint& p) const {
  TablePoint p0, g;
  if (!footprint(u, v, p0, g)) return false;
  p = {p0.x_m + z * g.x_m, p0.y_m + z * g.y_m};
  return true;
}

CameraRig overhead_camera(const RigDef& rig, const OverheadCameraDef& d) {
  if (!(d.width_px >= 16 && d.height_px >= 16 && d.height_m > 0 && d.fill > 0 && d.fill <= 1))
    throw Error("overhead camera: the image size, height and fill must be positive (fill at most 1)");
  const double w = rig.table_width_m, h = rig.table_height_m;
  const double f = d.fill * std::min(d.width_px * d.height_m / w, d.height_px * d.height_m / h);
  CameraRig c;
  c.present = true;
  c.image_width_px = d.width_px;
  c.image_height_px = d.height_px;
  c.has_intrinsics = true;
  c.fx_px = c.fy_px = f;
  c.cx_px = (d.width_px - 1) / 2.0;
  c.cy_px = (d.height_px - 1) / 2.0;
  c.dist = d.dist;
  // Looking straight down: camera x = table east, camera y = table south, optical axis down.
  Mat3 down;
  down << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  const Mat3 r = rot_z(d.roll_rad) * rot_x(d.tilt_rad) * down;
  const Vec3 centre(w / 2 + d.offset_x_m, h / 2 + d.offset_y_m, d.height_m);
  const Vec3 t = -r * centre;
  const std::array<std::array<double, 2>, 4> table = {{{0, 0}, {w, 0}, {w, h}, {0, h}}};
  for (int i = 0; i < 4; ++i) {
    const Vec3 xc = r * Vec3(table[i][0], table[i][1], 0) + t;
    if (!(xc.z() > 0)) throw Error("overhead camera: a table corner is behind the camera");
    const double x = xc.x() / xc.z(), y = xc.y() / xc.z();
    const auto& k = c.dist;
    const double r2 = x * x + y * y;
    const double radial = 1 + r2 * (k[0] + r2 * (k[1] + r2 * k[4]));
    const double u = f * (x * radial + 2 * k[2] * x * y + k[3] * (r2 + 2 * x * x)) + c.cx_px;
    const double v = f * (y * radial + k[2] * (r2 + 2 * y * y) + 2 * k[3] * x * y) + c.cy_px;
    if (!(u >= 0 && u <= d.width_px - 1 && v >= 0 && v <= d.height_px - 1))
      throw Error(fmt::format("overhead camera: the table's corner {} falls outside the {}x{} image", i, d.width_px,
                              d.height_px));
    c.table_corners_px[i] = {u, v};
  }
  if (!d.intrinsics) {
    c.has_intrinsics = false;
    c.fx_px = c.fy_px = c.cx_px = c.cy_px = 0;
    c.dist = {};
  }
  return c;
}

}  // namespace gs::render
