// SPDX-License-Identifier: MIT
// The eight rig lights as a bit mask, and conversions to names and directions.
//
// Why it exists: the firmware, the recording format and the command line all speak of the
// lights as one byte, bit 0 = N, 1 = NE, 2 = E, 3 = SE, 4 = S, 5 = SW, 6 = W, 7 = NW, while
// people write "N,NE" and controllers produce a direction. The frame is the table's: x east,
// y north; light k sits in direction angle_rad = pi/2 - k*pi/4 from the table centre, and a lit
// light pulls the kilobots toward itself.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace gs::hardware {

inline constexpr std::array<std::string_view, 8> kLightNames = {"N", "NE", "E", "SE", "S", "SW", "W", "NW"};

/// "N,NE" (case-insensitive, blanks allowed, "" = none) -> mask; throws gs::Error naming the bad token.
std::uint8_t parse_light_names(std::string_view list);
/// "5", "0x05" -> mask; throws gs::Error unless 0..255.
std::uint8_t parse_mask_value(std::string_view text);
/// mask -> "N,E" ("" for 0).
std::string light_names(std::uint8_t mask);
/// Unit vector (x east, y north) toward light k (0..7).
std::array<double, 2> light_direction(int k);
/// Index 0..7 of the light whose direction is nearest to the direction (ux, uy) (not both 0).
int nearest_light(double ux, double uy);

}  // namespace gs::hardware
