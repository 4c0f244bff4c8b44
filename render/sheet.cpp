// SPDX-License-Identifier: MIT
#include "render/sheet.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/csv.h"
#include "core/error.h"
#include "render/renderer.h"

namespace gs::render {

Image compose_sheet(const std::vector<SheetTile>& tiles, const SheetOptions& opt) {
  if (tiles.empty()) throw Error("sheet: no frames");
  const int tw = tiles[0].image.width, th = tiles[0].image.height;
  for (const SheetTile& t : tiles) {
    if (t.image.width != tw || t.image.height != th || t.image.channels != 3) {
      throw Error("sheet: all tiles must be RGB and of one size");
    }
  }
  const int n = static_cast<int>(tiles.size());
  int cols = opt.columns > 0 ? opt.columns : (n <= 4 ? n : static_cast<int>(std::ceil(std::sqrt(n))));
  cols = std::clamp(cols, 1, n);
  const int rows = (n + cols - 1) / cols;
  const int gap = std::max(0, opt.gap_px);
  Image sheet;
  sheet.width = cols * tw + (cols + 1) * gap;
  sheet.height = rows * th + (rows + 1) * gap;
  sheet.channels = 3;
  sheet.pixels.assign(static_cast<std::size_t>(sheet.width) * sheet.height * 3, 255);
  const double font = opt.label_font_px > 0.0 ? opt.label_font_px : std::max(10.0, std::round(th / 18.0));
  for (int i = 0; i < n; ++i) {
    const int x0 = gap + (i % cols) * (tw + gap), y0 = gap + (i / cols) * (th + gap);
    const Image& img = tiles[static_cast<std::size_t>(i)].image;
    for (int y = 0; y < th; ++y) std::memcpy(sheet.row(y0 + y) + 3 * x0, img.row(y), static_cast<std::size_t>(tw) * 3);
    if (!tiles[static_cast<std::size_t>(i)].label.empty()) {
      draw_label(sheet, tiles[static_cast<std::size_t>(i)].label, x0 + 0.5 * font, y0 + 0.5 * font, font);
    }
  }
  return sheet;
}

std::vector<double> parse_times(const std::string& list) {
  std::vector<double> out;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t comma = std::min(list.find(',', start), list.size());
    std::string item = list.substr(start, comma - start);
    item.erase(0, item.find_first_not_of(" \t"));
    item.erase(item.find_last_not_of(" \t") + 1);
    double t = 0.0;
    if (item.empty() || !parse_double(item, t) || t < 0.0) {
      throw Error("--sheet: '" + item + "' is not a time in seconds (expected t1,t2,... with t >= 0)");
    }
    out.push_back(t);
    start = comma + 1;
  }
  return out;
}

}  // namespace gs::render
