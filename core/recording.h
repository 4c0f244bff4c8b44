// SPDX-License-Identifier: MIT
// Recordings of kilobots on the rig: the folder format shared by the hardware tracker, the
// simulator (`globalswarm run --record DIR`) and the fit (`globalswarm fit`). fit/README.md
// documents the format; in short, a recording is a folder holding
//   robots.csv  t_s,id,x_m,y_m[,theta_rad][,frame]  one row per detected robot per camera frame; times
//               never decrease; integer ids, unique within a frame; robots may be missing
//   lights.csv  t_s,mask   one row per change of the lights; mask 0..255, bit 0 = N ... 7 = NW
//   object.csv  t_s,x_m,y_m,theta_rad[,frame]   (optional) the pushed object
//   rig.toml    (optional) the rig; absent = the paper's rig (RigDef defaults), [camera] the overhead camera
// in table coordinates: metres, origin at the table's south-west corner, x east, y north.
//
// Why it lives in core: the hardware module writes recordings from the real rig and the fit reads
// them; neither may depend on the other, so the one reader and writer are here.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "core/camera_rig.h"
#include "core/run.h"
#include "core/scenario.h"

namespace gs {

/// rig.toml: the rig geometry plus what the camera saw.
struct RecordingRig {
  RigDef rig;                      ///< table size and lights (explicit positions or the square)
  double robot_radius_m = 0.0165;  ///< 33 mm kilobots
  double camera_hz = 10.0;         ///< nominal frame rate
  double object_length_m = 0.0;    ///< the pushed object's size (major, minor axis); 0 = not given
  double object_width_m = 0.0;
  CameraRig camera;  ///< [camera]: the overhead camera (core/camera_rig.h); absent = not given
};

struct Detection {
  double t_s = 0;
  int id = 0;
  double x_m = 0, y_m = 0;
  double theta_rad = std::numeric_limits<double>::quiet_NaN();  ///< NaN when not recorded
  long frame = -1;  ///< the camera's frame index (video trackers); -1 when not recorded
};
struct LightChange {
  double t_s = 0;
  unsigned mask = 0;
  long line = 0;  ///< the lights.csv line it was read from, for error messages (0: not read from a file)
};
struct ObjectSample {
  double t_s = 0, x_m = 0, y_m = 0, theta_rad = 0;
  long frame = -1;  ///< the camera's frame index; -1 when not recorded
};

struct Recording {
  std::vector<Detection> robots;     ///< in file order (times non-decreasing)
  std::vector<LightChange> lights;   ///< in time order
  std::vector<ObjectSample> object;  ///< empty when there is no object.csv
  RecordingRig rig;
  bool has_theta = false;  ///< robots.csv had a theta_rad column
  bool has_frame = false;  ///< robots.csv and object.csv had a frame column (the video's frame index)
};

/// Reads a recording folder. Every problem throws gs::Error naming the file, line and column:
/// a missing folder, robots.csv or lights.csv, a missing column, NaN or garbage, time going
/// backwards, a mask outside 0..255 (unknown light bits), a duplicate id within one frame.
Recording read_recording(const std::string& dir);
/// Reads a lights.csv (t_s,mask) with read_recording's checks (a light log of the rig).
std::vector<LightChange> read_light_changes(const std::string& path);
/// Reads only rig.toml (defaults for absent keys; unknown keys are errors).
RecordingRig read_recording_rig(const std::string& path);

/// Writes a recording folder atomically per file (object.csv only when there are samples,
/// lights.csv only when there are light changes: a video tracked without its light log).
void write_recording(const std::string& dir, const Recording& rec);
/// Writes only rig.toml (atomically), as write_recording() does.
void write_recording_rig(const std::string& path, const RecordingRig& rig);

/// What `run --record` adds to a simulated run: the camera's rate and its imperfections, so tests
/// can make realistic recordings whose truth is known.
struct RecordOptions {
  std::string dir;
  double camera_hz = 10.0;      ///< frames per second; rounded to a whole number of steps
  double noise_m = 0.0;         ///< sd of Gaussian tracking noise per axis, m
  double dropout = 0.0;         ///< probability that a robot is missing from a frame
  double outliers = 0.0;        ///< probability that a detection is a random point on the table
  double object_noise_m = 0.0;  ///< sd of the object's tracking noise, m (and m / (L/2) rad)
  unsigned long long seed = 1;  ///< seed of the imperfections (the run's seed by default)
};
/// An observer that samples a lights-mode World into a Recording and writes it at the end.
/// Throws gs::Error if the scenario is not in lights mode or the options are out of range.
std::unique_ptr<RunObserver> make_recorder(const Scenario& s, const RecordOptions& opt);

}  // namespace gs
