// SPDX-License-Identifier: MIT
// What claims.cpp and original_comparison.cpp share: the folder names of the claim runs, and the
// rows of the comparison with the original simulations. Internal to the reports module.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "reports/reference_values.h"

namespace gs::reports::detail {

/// C as it appears in run folder names: "0.625", "1" (the shortest form).
std::string point_key(double c);
/// A pushing point's label as it appears in JSON keys: "5L/8" -> "5L8".
std::string label_key(const std::string& label);

/// A start angle as it appears in run folder names: "p30", "z0", "n15".
std::string tilt_key(int tilt_deg);

/// The claim runs' folder names, under RUNS_DIR.
std::string door_noise_run(double c, int seed);             ///< "door_noise_c0.625_s1"
std::string door_run(const PushingPoint& c);                ///< "door_c0.625"
std::string translation_run(int tilt_deg);                  ///< "translation_p30", "_z0", "_n15"
std::string rig_door_run(const PushingPoint& c, int seed);  ///< "rig_door_c1_s2"
/// "translation_noise_p30_s7", "line_noise_s3", "pose_noise_s3", "pose_naive_noise_s3".
std::string translation_noise_run(int tilt_deg, int seed);
std::string task_noise_run(const char* task, int seed);

/// The rows of the comparison table (claims.h), appended to `rows`, one function per group of
/// ReferenceValues::original: the translation's x (one row per start angle), the orientation's
/// time to its first target, the line's x at each time the run covers, the door angles.
void compare_translation_x(const std::string& runs_dir, const ReferenceValues& ref, nlohmann::json& rows);
void compare_orientation_first_target(const std::string& runs_dir, const ReferenceValues& ref, nlohmann::json& rows);
void compare_line_x(const std::string& runs_dir, const ReferenceValues& ref, nlohmann::json& rows);
void compare_door_angles(const std::string& runs_dir, const ReferenceValues& ref, nlohmann::json& rows);

}  // namespace gs::reports::detail
