// SPDX-License-Identifier: MIT
// RobotTracker on detections whose truth is known: ids kept through motion, crossings and
// short absences, lost after hide_s, optimal (not greedy) assignment, and the switch estimate.
#include "hardware/vision/robot_tracker.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>

namespace gs::hardware::vision {
namespace {

constexpr double kDt = 1.0 / 30;

// id of the output nearest to p (within 5 mm), or -1.
int id_at(const std::vector<TrackedRobot>& out, cv::Point2d p) {
  for (const auto& r : out)
    if (std::hypot(r.p_m.x - p.x, r.p_m.y - p.y) < 0.005) return r.id;
  return -1;
}

TEST(RobotTracker, KeepsIdsOfAMovingPackWithNoiseAndDropouts) {
  // 40 robots in a touching grid drifting at 1 cm/s with wobble, 0.5 mm noise, 5 % dropouts.
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0, 0.0005);
  std::uniform_real_distribution<double> u(0, 1);
  RobotTracker tr;
  std::vector<cv::Point2d> truth;
  for (int i = 0; i < 40; ++i) truth.push_back({0.3 + 0.034 * (i % 8), 0.3 + 0.034 * (i / 8)});
  std::map<int, int> id_of;  // truth index -> id
  long switches = 0, seen = 0, frames = 0;
  std::vector<TrackedRobot> out;
  for (int k = 0; k < 600; ++k, ++frames) {
    const double t = k * kDt;
    std::vector<cv::Point2d> det;
    std::vector<int> which;
    for (std::size_t i = 0; i < truth.size(); ++i) {
      truth[i] += cv::Point2d(0.01 * kDt, 0.004 * std::sin(0.5 * t + double(i)) * kDt);
      if (u(rng) < 0.05) continue;
      det.push_back(truth[i] + cv::Point2d(noise(rng), noise(rng)));
      which.push_back(int(i));
    }
    tr.update(t, det, out);
    for (std::size_t j = 0; j < det.size(); ++j) {
      const int id = id_at(out, det[j]);
      if (id < 0) continue;
      ++seen;
      auto it = id_of.find(which[j]);
      if (it != id_of.end() && it->second != id) ++switches;
      id_of[which[j]] = id;
    }
  }
  EXPECT_EQ(switches, 0);
  EXPECT_EQ(tr.summary().tracks_started, 40);
  EXPECT_EQ(tr.summary().tracks_lost, 0);
  EXPECT_GT(tr.summary().gaps_bridged, 500);  // 5 % of 24,000 detections missing, each bridged
  EXPECT_EQ(tr.summary().estimated_switches, 0);
  EXPECT_GT(seen, long(0.94 * 40 * frames));
}

TEST(RobotTracker, AHiddenRobotKeepsItsIdForLessThanASecondAndLosesItAfter) {
  RobotTracker tr;
  std::vector<TrackedRobot> out;
  double t = 0;
  auto frame = [&](bool a_visible) {
    std::vector<cv::Point2d> det = {{0.5, 0.5}};
    if (a_visible) det.push_back({0.7, 0.5});
    tr.update(t, det, out);
    t += kDt;
  };
  for (int k = 0; k < 10; ++k) frame(true);
  const int id_a = id_at(out, {0.7, 0.5});
  ASSERT_GE(id_a, 0);
  for (int k = 0; k < 27; ++k) frame(false);  // 0.9 s hidden
  frame(true);
  EXPECT_EQ(id_at(out, {0.7, 0.5}), id_a);
  EXPECT_EQ(tr.summary().gaps_bridged, 1);
  for (int k = 0; k < 40; ++k) frame(false);  // 1.33 s hidden: lost
  EXPECT_EQ(tr.summary().tracks_lost, 1);
  frame(true);
  frame(true);
  const int id_b = id_at(out, {0.7, 0.5});
  EXPECT_GE(id_b, 0);
  EXPECT_NE(id_b, id_a);
  EXPECT_EQ(tr.summary().reacquired, 1);  // a new id where one was just lost: counted as a likely switch
  EXPECT_EQ(tr.summary().estimated_switches, 1);
}

TEST(RobotTracker, TheAssignmentIsOptimalNotGreedy) {
  // Two tracks at x = 0 and x = 0.010; detections at 0.006 and 0.016. Greedy (nearest first)
  // would give the 0.006 to the second track (0.004 away) and leave the first one without a
  // match; the least-squares assignment moves both by 0.006.
  TrackerOptions o;
  o.confirm_hits = 1;
  RobotTracker tr(o);
  std::vector<TrackedRobot> out;
  tr.update(0, {{0.5, 0.5}, {0.51, 0.5}}, out);
  ASSERT_EQ(out.size(), 2u);
  const int a = id_at(out, {0.5, 0.5}), b = id_at(out, {0.51, 0.5});
  tr.update(kDt, {{0.506, 0.5}, {0.516, 0.5}}, out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(id_at(out, {0.506, 0.5}), a);
  EXPECT_EQ(id_at(out, {0.516, 0.5}), b);
}

TEST(RobotTracker, OneSpuriousDetectionMakesNoRobot) {
  RobotTracker tr;
  std::vector<TrackedRobot> out;
  tr.update(0, {{0.5, 0.5}}, out);
  for (int k = 1; k < 30; ++k) {
    std::vector<cv::Point2d> det = {{0.5, 0.5}};
    if (k == 10) det.push_back({1.0, 1.0});  // once
    tr.update(k * kDt, det, out);
    EXPECT_EQ(out.size(), 1u);
  }
  EXPECT_EQ(tr.summary().tracks_started, 1);
  EXPECT_EQ(tr.summary().tentative_dropped, 1);
}

}  // namespace
}  // namespace gs::hardware::vision
