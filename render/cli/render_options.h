// SPDX-License-Identifier: MIT
// Option parsing shared by `globalswarm render` and `globalswarm run --frames`.
#pragma once

#include <string>

namespace gs::render::cli {

/// Parses "WxH" (e.g. "1280x720"); throws gs::Error for anything else or sizes outside 16..16384.
void parse_size(const std::string& text, int& width_px, int& height_px);

}  // namespace gs::render::cli
