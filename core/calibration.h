// SPDX-License-Identifier: MIT
// calibration.toml: what `globalswarm fit` measured, and how `globalswarm run --calibration`
// applies it to a scenario.
//
//   [robot]   speed_mps, speed_mps_sd, response_time_s, response_time_s_sd (+ *_status)
//   [object]  ground_friction, ground_friction_sd (+ ground_friction_status), when object data exist
//   [fit]     residual_rms_m, samples, time_span_s, segments, object_residual_rms_m, object_samples, ...
// A parameter the data could not identify has status "not identifiable: <reason>" and no value,
// so it is never mistaken for a measurement.
//
// Why in core: the run command (core) loads it; the fit (fit/) writes it with the same code.
#pragma once

#include <optional>
#include <string>

#include "core/scenario.h"

namespace gs {

struct CalibratedValue {
  std::optional<double> value, sd;    ///< absent when not identified
  std::string status = "not fitted";  ///< "fitted", "not identifiable: ...", "not fitted"
};

struct Calibration {
  CalibratedValue speed_mps, response_time_s;
  bool has_object = false;
  CalibratedValue ground_friction;
  double residual_rms_m = 0;         ///< stage 1, free-motion position residuals
  long samples = 0;                  ///< stage 1 position samples used (each gives x and y)
  long segments = 0;                 ///< stage 1 free-motion segments
  double time_span_s = 0;            ///< of the recording's robot data
  double object_residual_rms_m = 0;  ///< stage 2
  long object_samples = 0;
  std::string recording;  ///< provenance
};

std::string to_toml(const Calibration& c);
/// Reads calibration.toml; errors name the file, line and key.
Calibration read_calibration(const std::string& path);
/// Sets kilobot.speed_mps, kilobot.response_time_s and physics.object_ground_friction from the
/// identified values, and calibration_file. Returns a line per value applied, for the log.
std::string apply_calibration(const Calibration& c, const std::string& path, Scenario& s);

}  // namespace gs
