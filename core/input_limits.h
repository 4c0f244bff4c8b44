// SPDX-License-Identifier: MIT
// The limits on what core reads, and where the other modules keep theirs.
//
// Why it exists: every reader must refuse an input that would make it allocate without bound or
// run for ever, before doing so, with a message that states the limit. Core's limits live here,
// in one place, so that the documentation, the readers and the bad-input tests agree. The
// modules above core cannot be included from here (dependencies point one way), so their limits
// stay beside their readers:
//   hardware/tracker.h        TrackerOptions::max_line_bytes, 4096 bytes per tracker line
//   hardware/serial_port.h    SerialPort::kMaxLine, 256 bytes per line from the light firmware
//   render/image/png.cpp      kMaxSide 32768 px, kMaxBytes 512 MiB decoded, kMaxDeflateRatio
//                             1032:1 of file to pixels, kMaxChunkBytes 16 MiB per ancillary chunk
//   reports/figure_def.cpp    kMaxFigureSimulations 100,000 per figure, kMaxTilePx 4096 px,
//                             kMaxSheetPixels 1e8 and kMaxSheetTimes 64 per contact sheet
// The scenario reader's per-field ranges (robot radius, time step, ...) are in its field table,
// core/scenario_io.cpp, each with the reason for its bounds.
#pragma once

#include <cstddef>
#include <string>

namespace gs {

/// Longest line any line-based reader accepts (CSV files, tracker streams use their own smaller
/// limit), bytes. A longer line is refused while it is being read, never held in memory.
inline constexpr std::size_t kMaxLineBytes = std::size_t(1) << 20;  // 1 MiB

/// Largest TOML file read (scenarios, sweeps, figure definitions, calibrations, rig.toml),
/// bytes. The built-in scenarios are about 3 KiB; the file is refused before it is read.
inline constexpr std::size_t kMaxTomlBytes = std::size_t(4) << 20;  // 4 MiB

/// Most robots in one scenario. Box2D keeps every body, fixture and contact in memory (about
/// 1 KiB per robot in a packed swarm) and steps in O(n) to O(n log n); at this count one second
/// of simulated time already takes minutes. A count above it is refused before anything is
/// allocated.
inline constexpr int kMaxRobots = 200000;
/// Most robots in a random start layout: robots are placed by rejection against every robot
/// already placed, O(n^2), so 20,000 already costs about 10^9 distance tests.
inline constexpr int kMaxRandomLayoutRobots = 20000;

/// Most steps in one run (run.duration_s / physics.dt_s): at about 0.1 ms per step for 144
/// robots, 1e9 steps is more than a day of computing; a larger count is a unit mistake.
inline constexpr double kMaxSteps = 1e9;

/// Most runs in one sweep (parameter points x seeds), and most values one range or one seed
/// count may give: a sweep's plan (run_spec) and its journal are held in memory.
inline constexpr std::size_t kMaxSweepRuns = 100'000'000;
inline constexpr double kMaxSweepRangeValues = 1e7;
inline constexpr long kMaxSweepSeeds = 10'000'000;

/// Reads a whole text file of at most `max_bytes` (a larger file throws gs::Error naming the
/// file, its size and the limit, before reading it); NUL bytes throw too ("FILE:LINE: binary
/// data (NUL byte) in a text file"). For TOML inputs.
std::string read_text_file(const std::string& path, std::size_t max_bytes = kMaxTomlBytes);

}  // namespace gs
