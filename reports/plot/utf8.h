// SPDX-License-Identifier: MIT
// Strict UTF-8 decoding for plot labels.
//
// Why it exists: cairo refuses invalid UTF-8 by putting the whole drawing into an error state,
// and a label with a character the font lacks draws an empty box. Both are caught before
// drawing, with a message that names the label.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace gs::plot {

/// Code points of `text`, or nullopt if it is not valid UTF-8 (overlong forms, surrogates and
/// values above U+10FFFF are invalid).
std::optional<std::vector<std::uint32_t>> decode_utf8(std::string_view text);

}  // namespace gs::plot
