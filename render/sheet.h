// SPDX-License-Identifier: MIT
// Contact sheets: frames at chosen times side by side in a grid, each labelled with its time.
//
// Why it exists: Figs. 6, 7 and 9 of the paper are such sheets (line following at several
// times; naive against perpendicular pushing; the stages of pose control).
#pragma once

#include <string>
#include <vector>

#include "render/image/image.h"

namespace gs::render {

struct SheetTile {
  Image image;        ///< RGB; all tiles the same size
  std::string label;  ///< e.g. "t = 12.0 s"
};

struct SheetOptions {
  int columns = 0;  ///< 0: all in one row up to 4 tiles, else ceil(sqrt(n))
  int gap_px = 8;
  double label_font_px = 0.0;  ///< 0: tile height / 18
};

/// Lays the tiles out left to right, top to bottom, on a white background.
/// Throws gs::Error for no tiles or tiles of different sizes.
Image compose_sheet(const std::vector<SheetTile>& tiles, const SheetOptions& options = {});

/// Parses "t1,t2,..." (seconds, finite, >= 0). Throws gs::Error naming the bad entry.
std::vector<double> parse_times(const std::string& list);

}  // namespace gs::render
