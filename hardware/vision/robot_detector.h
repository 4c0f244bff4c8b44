// SPDX-License-Identifier: MIT
// RobotDetector: kilobots found in one camera frame, as the centres of their tops in pixels.
//
// Why this method: kilobots pressed into a pack touch, and a thresholded pack is one solid blob,
// so blob or distance-transform methods find its outer robots and lose the inner ones. What a
// pack still shows is most of each robot's outline: two touching discs meet at one point, and a
// few millimetres from it the wedge of table between them is already a pixel wide. So edges vote
// for centres, as a Hough transform for circles of the one known radius: every edge pixel whose
// dark side is robot-dark and whose bright side looks like the table votes for the point one
// radius into the dark side, along its gradient. Robots' outlines pile their votes up at their
// centres; straight edges (the table's border) and the LED spots (bright side brighter than the
// table or coloured) give none or spread ones. Peaks of the vote map, at least 1.5 radii apart,
// are robots; each is refined by a least-squares circle through the edge pixels that voted for
// it (sub-pixel), so its score is how much of its outline was seen.
//   * Brightness: the floodlights switching change the whole image's brightness from one frame
//     to the next, and vignetting changes it across the frame. Every test is relative to the
//     empty table's brightness B, estimated per frame from the frame itself: a max (for dark
//     robots; min for light ones) filter over about three robot diameters at 1/8 resolution,
//     blurred and scaled back up.
//   * Polarity: robots darker or lighter than the table, set in rig.toml or decided on the first
//     frame: the one under which more robots show at least half their outline.
//   * The object (its colour) is found by RobotDetector too, as a mask, for ObjectLocator.
// Units: pixels (OpenCV's), the radius from the camera model at the robots' height.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "core/camera_rig.h"
#include "hardware/vision/table_camera.h"

namespace gs::hardware::vision {

struct DetectorOptions {
  double robot_radius_m = 0.0165;
  RobotPolarity polarity = RobotPolarity::automatic;
  double edge_contrast = 0.14;        ///< |Sobel| / (4 B): the step an edge pixel must show, as a fraction of B
  double dark_ratio = 0.28;           ///< a robot's side of an edge is darker than this fraction of B
  double table_ratio = 0.15;          ///< the other side is brighter by at least this fraction of B ...
  double glare_ratio = 1.22;          ///< ... and at most this (brighter: an LED)
  double max_chroma = 0.30;           ///< the table's side is grey: (max - min) / max of its RGB below this
  double min_score = 0.28;            ///< a robot shows at least this fraction of a full outline's votes
  double second_chance_score = 0.12;  ///< the same near a tracked robot's predicted position
};

struct RobotDetection {
  cv::Point2d px;        ///< centre of the robot's top, pixels
  double score = 0;      ///< fraction of a full outline's votes
  double radius_px = 0;  ///< fitted radius
};

class RobotDetector {
 public:
  RobotDetector(const TableCamera& camera, const DetectorOptions& options);

  /// Finds robots in a BGR frame (8-bit, 3 channels, the camera's image size).
  void detect(const cv::Mat& bgr, std::vector<RobotDetection>& out);
  /// After detect(): the best vote peak within `radius_px` of each position in `near` that
  /// scores at least second_chance_score and is not within 1.5 radii of an accepted detection
  /// (tracked robots the first pass missed). Appends found ones to `out`; returns how many.
  int detect_near(const std::vector<cv::Point2d>& near, double radius_px, std::vector<RobotDetection>& out);

  /// The polarity in use (decided on the first frame when automatic).
  RobotPolarity polarity() const { return polarity_; }
  /// The robot radius in pixels at the table's centre.
  double radius_px() const { return radius_px_; }
  /// The frame's gray image (the ROI of it; valid after detect()).
  const cv::Mat& gray() const { return gray_; }
  /// The empty table's brightness at ROI pixel (x, y) (valid after detect()).
  std::uint8_t background_at(int x, int y) const;
  const cv::Rect& roi() const { return roi_; }

 private:
  struct Vote {
    float x, y;    // vote position (ROI pixels)
    float ex, ey;  // the edge point (ROI pixels, sub-pixel)
    float nx, ny;  // its normal, out of the robot
    float w;       // weight
  };
  void estimate_background();
  void first_pass(const cv::Mat& bgr);  // background, votes, peaks, refinement
  void collect_votes(const cv::Mat& bgr);
  bool refine(cv::Point2d start, RobotDetection& out) const;
  void complete_packs();
  bool near_accepted(cv::Point2d px, double dist) const;  // full-frame pixels
  /// The highest score within `reach` of q (ROI px) if at least min_score: its position (ROI px).
  bool best_peak(cv::Point2d q, double reach, double min_score, cv::Point2d& at, double& score) const;
  double local_radius(double x, double y) const;         // ROI pixels
  cv::Point2d local_parallax(double x, double y) const;  // foot minus top, ROI pixels

  const TableCamera& camera_;
  DetectorOptions opt_;
  RobotPolarity polarity_;
  double radius_px_ = 10;
  cv::Rect roi_;
  cv::Mat table_mask_;     // ROI-sized, 255 inside the table (dilated a little)
  cv::Mat table_mask_h_;   // the same at half resolution
  cv::Mat radius_grid_;    // CV_32F, radius in px per 32x32 cell of the ROI
  cv::Mat parallax_grid_;  // CV_32FC2, a robot's foot minus its top in px, per cell
  cv::Mat gray_;           // the ROI of the frame
  cv::Mat bg_small_;       // the empty table's brightness at 1/8 of the ROI's resolution
  cv::Mat dx_, dy_;        // its Sobel gradients
  cv::Mat acc_, score_;    // vote accumulator and its 3x3 sums, half the ROI's resolution
  std::vector<Vote> votes_;
  std::vector<std::vector<int>> vote_grid_;  // vote indices per cell of cell_px_
  int grid_w_ = 0, grid_h_ = 0;
  double cell_px_ = 8;
  double full_votes_ = 1;  // the votes of a fully visible robot, for scores
  std::vector<RobotDetection> accepted_;
};

}  // namespace gs::hardware::vision
