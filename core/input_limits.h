// SPDX-License-Identifier: MIT
// The documented limits on what globalswarm reads (README, "Input limits").
//
// Why it exists: every reader must refuse an input that would make it allocate without bound or
// run for ever, before doing so, with a message that states the limit. The limits live here, in
// one place, so that the README, the readers and the bad-input tests agree.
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

/// Reads a whole text file of at most `max_bytes` (a larger file throws gs::Error naming the
/// file, its size and the limit, before reading it); NUL bytes throw too ("FILE:LINE: binary
/// data (NUL byte) in a text file"). For TOML inputs.
std::string read_text_file(const std::string& path, std::size_t max_bytes = kMaxTomlBytes);

}  // namespace gs
