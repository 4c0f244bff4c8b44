// SPDX-License-Identifier: MIT
// The door trajectory golden: 2 s of the built-in door scenario, every step, and the two
// tolerances it is compared with.
//
// Why two tolerances: the door run is chaotic once the swarm touches the door. Measured on this
// machine (tests/trajectory_tolerance_test.cpp keeps the measurement live): moving the start by ONE
// float ulp (Box2D 2.4 stores positions as 32-bit floats; a libm difference in sinf/cosf/atan2 is
// of that size) changes nothing beyond 2e-6 m, 1e-6 rad and 3e-6 m^2 before the first contact
// (step 72, t = 1.2 s), but from the first contact on the contact set differs and the swarm mean
// moves up to 8e-3 m, the door up to 1.5e-2 m and 2.5e-3 rad, n_contact by up to 74 of 144, within
// the 2 s. A 1 % change of the PD gain moves the mean by 0.09 m; 0.1 % by 0.01 m.
//  - approach window (t_s <= 1.15 s, before any contact): every column, |diff| <= 1e-5 + 1e-6 |e|
//    in its unit (5x the measured 1-ulp spread), forces 1e-3 N; catches a 0.1 % gain change
//    (3e-3 m within 0.1 s) by a factor of 300;
//  - whole run (0-2 s): the object pose, swarm mean, variances and goal with about 4x the measured
//    1-ulp spread; the contact-set-driven columns (n_contact, torques, u, mean velocity) are left
//    to the approach window and to the bit-exact state hashes (golden_state.h).
#pragma once

#include <string>
#include <vector>

#include "core/scenario.h"
#include "tests/csv_tolerance.h"

namespace gs::tests {

/// Columns kept in the baseline (new trajectory.csv columns do not break it).
const std::vector<std::string>& door_trajectory_columns();

/// Runs `scenario` for 2 s (trajectory every step) into work_dir and writes work_dir/trajectory_2s.csv
/// with door_trajectory_columns() only; returns that path.
std::string write_door_trajectory(gs::Scenario scenario, const std::string& work_dir);

CsvTolerance approach_tolerance();
CsvTolerance whole_run_tolerance();

}  // namespace gs::tests
