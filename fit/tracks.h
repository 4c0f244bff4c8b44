// SPDX-License-Identifier: MIT
// Internal to fit/: a recording read as one track per robot, and the recording's rig as a
// scenario. Shared by the robot stage (robot_stage.cpp), the object stage (push_windows.cpp) and
// the replay of a whole recording for the report (fit.cpp). Units: metres, seconds, radians.
#pragma once

#include <map>
#include <vector>

#include "core/geometry.h"
#include "core/recording.h"
#include "core/scenario.h"

namespace gs::fit::detail {

/// The simulator set up as the recording's rig: its table as the workspace (no inset), its
/// lights, robot radius and object size, kilobots driven by the lights with damped dynamics.
void use_recorded_rig(const Recording& rec, Scenario& s);

/// One robot's detections in time order (t_s, x_m, y_m).
struct Track {
  std::vector<double> t, x, y;
};

/// The cleaned tracks by id: gross outliers dropped (a detection more than outlier_m from the
/// median of its +-5 neighbours).
std::map<int, Track> clean_tracks(const Recording& rec, double outlier_m);

/// Position of a track at time t by linear interpolation, if a sample lies within max_gap_s.
bool track_at(const Track& tr, double t, double max_gap_s, Vec2& p);

/// Velocity (m/s) by a least-squares line through the samples within +-half_s of t; zero with
/// fewer than 3 samples.
Vec2 track_velocity(const Track& tr, double t, double half_s);

/// The object's pose at time t, interpolated between samples (the first or last sample outside
/// the recorded span); false when there are no samples.
bool object_at(const std::vector<ObjectSample>& ob, double t, Pose& p);

/// Signed distance (m) from p to a rectangle of half sizes half_l x half_w at pose o.
double rect_distance(Pose o, double half_l, double half_w, Vec2 p);

/// Throws gs::Error when a light change lies after the tracker's last frame (by more than 1.5
/// camera periods: a simulated recording logs the lights every step, the robots every frame).
/// Times that go backwards are refused by read_recording().
void check_light_log(const Recording& rec);

/// The part of a recording in [t0_s, t1_s]: its robot and object rows, the lights in force at t0_s
/// as the first change (at t0_s) and the changes after it up to t1_s; the same rig.
Recording cut_recording(const Recording& rec, double t0_s, double t1_s);

/// The light mask in force at time t (0 before the first change).
unsigned mask_at(const std::vector<LightChange>& l, double t);

}  // namespace gs::fit::detail
