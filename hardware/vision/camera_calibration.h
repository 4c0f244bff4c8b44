// SPDX-License-Identifier: MIT
// The overhead camera's intrinsics from chessboard pictures (`globalswarm camera-calibrate`).
//
// Why it exists: with the intrinsics, the tracker undistorts the lens and corrects the robots'
// positions for their height (table_camera.h); OpenCV's calibrateCamera computes them from views
// of a flat chessboard: the inner corners are found in each image (findChessboardCorners, then
// cornerSubPix to a tenth of a pixel), and the pinhole model with OpenCV's five distortion
// coefficients (k1, k2, p1, p2, k3) is fitted to all views at once. The RMS reprojection error
// tells how well the model fits (a good calibration: well under a pixel).
#pragma once

#include <string>
#include <vector>

#include "core/camera_rig.h"

namespace gs::hardware::vision {

struct CalibrationOptions {
  int board_cols = 9, board_rows = 6;  ///< inner corners (OpenCV's convention: a 10 x 7 squares board is 9x6)
  double square_m = 0.025;
  int min_views = 5;  ///< images in which the board must be found
};

struct CalibrationResult {
  CameraRig camera;                         ///< image size and intrinsics (no table corners)
  double rms_px = 0;                        ///< RMS reprojection error over all corners
  std::vector<std::string> used, rejected;  ///< images with and without the board found
  std::vector<double> per_view_rms_px;      ///< for `used`, in order
};

/// Calibrates from the images. Throws gs::Error naming the file for an unreadable image or one
/// whose size differs from the first, and when the board is found in fewer than min_views.
CalibrationResult calibrate_camera(const std::vector<std::string>& images, const CalibrationOptions& options);

/// The images a glob pattern names, sorted; throws gs::Error when there are none.
std::vector<std::string> expand_images(const std::string& pattern);

/// Parses "9x6" into inner-corner columns and rows (each 2..100).
void parse_board(const std::string& text, int& cols, int& rows);

/// camera.toml: the [camera] intrinsics of a calibration, with what to add (the table corners).
std::string calibration_toml(const CalibrationResult& r, const CalibrationOptions& o);

}  // namespace gs::hardware::vision
