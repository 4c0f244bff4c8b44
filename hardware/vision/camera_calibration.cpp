// SPDX-License-Identifier: MIT
#include "hardware/vision/camera_calibration.h"

#include <fmt/format.h>
#include <glob.h>

#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>  // IMREAD_GRAYSCALE (the library is loaded by Capture)
#include <opencv2/imgproc.hpp>

#include "core/csv.h"
#include "core/error.h"
#include "hardware/vision/capture/capture.h"

namespace gs::hardware::vision {

std::vector<std::string> expand_images(const std::string& pattern) {
  glob_t g{};
  const int rc = ::glob(pattern.c_str(), 0, nullptr, &g);
  std::vector<std::string> out;
  if (rc == 0)
    for (std::size_t i = 0; i < g.gl_pathc; ++i) out.push_back(g.gl_pathv[i]);
  globfree(&g);
  if (out.empty()) throw Error("camera-calibrate: no image matches '" + pattern + "'");
  std::sort(out.begin(), out.end());
  return out;
}

void parse_board(const std::string& text, int& cols, int& rows) {
  const auto x = text.find('x');
  std::int64_t c = 0, r = 0;
  if (x == std::string::npos || !parse_int(text.substr(0, x), c) || !parse_int(text.substr(x + 1), r) || c < 2 ||
      r < 2 || c > 100 || r > 100)
    throw Error("camera-calibrate: --board must be COLSxROWS of inner corners, e.g. 9x6 (each 2..100), not '" + text +
                "'");
  cols = int(c);
  rows = int(r);
}

CalibrationResult calibrate_camera(const std::vector<std::string>& images, const CalibrationOptions& o) {
  if (!(o.square_m > 0)) throw Error("camera-calibrate: --square-m must be positive");
  if (o.min_views < 3) throw Error("camera-calibrate: at least 3 views are needed");
  const cv::Size board(o.board_cols, o.board_rows);
  std::vector<cv::Point3f> grid;
  for (int r = 0; r < o.board_rows; ++r)
    for (int c = 0; c < o.board_cols; ++c) grid.push_back({float(c * o.square_m), float(r * o.square_m), 0.0f});
  CalibrationResult res;
  std::vector<std::vector<cv::Point3f>> obj;
  std::vector<std::vector<cv::Point2f>> img;
  cv::Size size;
  for (const auto& path : images) {
    cv::Mat im;
    if (!Capture::read_image(path, cv::IMREAD_GRAYSCALE, im)) throw Error(path + ": not an image OpenCV can read");
    if (size.area() == 0) size = im.size();
    if (im.size() != size)
      throw Error(fmt::format("{}: {}x{}, but {} is {}x{}: calibrate one camera setting at a time", path, im.cols,
                              im.rows, images.front(), size.width, size.height));
    std::vector<cv::Point2f> corners;
    const bool found = cv::findChessboardCorners(
        im, board, corners, cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE | cv::CALIB_CB_FAST_CHECK);
    if (!found) {
      res.rejected.push_back(path);
      continue;
    }
    cv::cornerSubPix(im, corners, cv::Size(11, 11), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 50, 0.001));
    obj.push_back(grid);
    img.push_back(corners);
    res.used.push_back(path);
  }
  if (int(res.used.size()) < o.min_views)
    throw Error(
        fmt::format("camera-calibrate: the {}x{} board was found in {} of {} images; at least {} are needed "
                    "(check --board: inner corners, e.g. 9x6 for 10 x 7 squares)",
                    o.board_cols, o.board_rows, res.used.size(), images.size(), o.min_views));
  cv::Mat k, d;
  std::vector<cv::Mat> rvecs, tvecs;
  res.rms_px = cv::calibrateCamera(obj, img, size, k, d, rvecs, tvecs);
  for (std::size_t v = 0; v < obj.size(); ++v) {
    std::vector<cv::Point2f> proj;
    cv::projectPoints(obj[v], rvecs[v], tvecs[v], k, d, proj);
    double se = 0;
    for (std::size_t i = 0; i < proj.size(); ++i) se += std::pow(cv::norm(proj[i] - img[v][i]), 2);
    res.per_view_rms_px.push_back(std::sqrt(se / double(proj.size())));
  }
  auto& c = res.camera;
  c.image_width_px = size.width;
  c.image_height_px = size.height;
  c.has_intrinsics = true;
  c.fx_px = k.at<double>(0, 0);
  c.fy_px = k.at<double>(1, 1);
  c.cx_px = k.at<double>(0, 2);
  c.cy_px = k.at<double>(1, 2);
  for (int i = 0; i < 5 && i < int(d.total()); ++i) c.dist[std::size_t(i)] = d.at<double>(i);
  return res;
}

std::string calibration_toml(const CalibrationResult& r, const CalibrationOptions& o) {
  const auto& c = r.camera;
  auto n = [](double x) { return fmt::format("{}", x); };
  return fmt::format(
      "# globalswarm camera-calibrate: the {}x{} board ({} m squares) in {} of {} images; RMS reprojection error "
      "{:.4f} px.\n"
      "# Copy this table into the rig's rig.toml and add table_corners_px = [[u, v], [u, v], [u, v], [u, v]]: the\n"
      "# image positions (pixels of this camera, as it films) of the table's SW, SE, NE and NW corners.\n"
      "[camera]\nimage_size_px = [{}, {}]\nfx = {}\nfy = {}\ncx = {}\ncy = {}\ndist = [{}, {}, {}, {}, {}]\n",
      o.board_cols, o.board_rows, n(o.square_m), r.used.size(), r.used.size() + r.rejected.size(), r.rms_px,
      c.image_width_px, c.image_height_px, n(c.fx_px), n(c.fy_px), n(c.cx_px), n(c.cy_px), n(c.dist[0]), n(c.dist[1]),
      n(c.dist[2]), n(c.dist[3]), n(c.dist[4]));
}

}  // namespace gs::hardware::vision
