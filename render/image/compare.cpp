// SPDX-License-Identifier: MIT
#include "render/image/compare.h"

#include <fmt/core.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <vector>

#include "core/error.h"

namespace gs::render {
namespace {

void check_consistent(const Image& img, const char* which) {
  if ((img.channels != 3 && img.channels != 4) || img.width < 0 || img.height < 0 ||
      img.pixels.size() != static_cast<std::size_t>(img.width) * img.height * img.channels)
    throw Error(fmt::format("compare: {} image is inconsistent ({}x{}x{}, {} bytes)", which, img.width, img.height,
                            img.channels, img.pixels.size()));
}

struct Worst {
  int delta = 0, x = -1, y = -1;
};

std::string percent(double f) { return fmt::format("{:.3f}%", 100.0 * f); }

}  // namespace

CompareResult compare(const Image& actual, const Image& expected, const CompareOptions& options) {
  check_consistent(actual, "actual");
  check_consistent(expected, "expected");
  CompareResult r;
  r.options = options;
  r.actual_width = actual.width;
  r.actual_height = actual.height;
  r.expected_width = expected.width;
  r.expected_height = expected.height;
  r.same_size = actual.width == expected.width && actual.height == expected.height;
  if (!r.same_size) {
    r.message = fmt::format("size mismatch: actual {}x{}, expected {}x{} (width x height, pixels)", actual.width,
                            actual.height, expected.width, expected.height);
    return r;
  }

  // One pass: per-pixel largest channel difference, sum of squares, and the five worst pixels
  // (Magnum style: the first ones in raster order win ties).
  std::array<Worst, 5> worst{};
  std::uint64_t sum_sq = 0;  // exact: at most 3 * 255^2 * 2^30 fits easily
  const int ca = actual.channels, ce = expected.channels;
  for (int y = 0; y < actual.height; ++y) {
    const std::uint8_t* a = actual.row(y);
    const std::uint8_t* e = expected.row(y);
    for (int x = 0; x < actual.width; ++x, a += ca, e += ce) {
      int pix_max = 0;
      for (int c = 0; c < 3; ++c) {
        const int d = std::abs(int{a[c]} - int{e[c]});
        sum_sq += static_cast<std::uint64_t>(d * d);
        if (d > r.max_delta) {
          r.max_delta = d;
          r.max_x = x;
          r.max_y = y;
          r.max_channel = c;
        }
        pix_max = std::max(pix_max, d);
      }
      if (pix_max == 0) continue;
      ++r.differing_pixels;
      if (pix_max > options.max_delta) ++r.above_tolerance;
      if (pix_max > worst.back().delta) {
        worst.back() = {pix_max, x, y};
        std::stable_sort(worst.begin(), worst.end(), [](const Worst& p, const Worst& q) { return p.delta > q.delta; });
      }
    }
  }
  const double n_pix = static_cast<double>(actual.width) * actual.height;
  r.rms = n_pix > 0 ? std::sqrt(static_cast<double>(sum_sq) / (3.0 * n_pix)) : 0.0;
  r.differing_fraction = n_pix > 0 ? static_cast<double>(r.differing_pixels) / n_pix : 0.0;
  r.identical = r.differing_pixels == 0;
  r.passed = r.identical || (r.max_delta <= options.max_delta && r.differing_fraction <= options.max_fraction);

  const char* verdict = r.identical ? "identical" : r.passed ? "same within tolerance" : "DIFFERENT";
  r.message = fmt::format(
      "{}: {}x{} pixels; rms {:.4f} (0-255, RGB); max delta {} (tolerance {}); differing pixels {} "
      "= {} (tolerance {}); above tolerance {}",
      verdict, actual.width, actual.height, r.rms, r.max_delta, options.max_delta, r.differing_pixels,
      percent(r.differing_fraction), percent(options.max_fraction), r.above_tolerance);
  if (!r.identical) {
    static const char* names = "RGB";
    const std::uint8_t* a = actual.row(r.max_y) + r.max_x * ca;
    const std::uint8_t* e = expected.row(r.max_y) + r.max_x * ce;
    r.message += fmt::format(
        "\n  largest difference at x={} y={} (row 0 = top), channel {}: expected "
        "({},{},{}) actual ({},{},{})",
        r.max_x, r.max_y, names[r.max_channel], e[0], e[1], e[2], a[0], a[1], a[2]);
    r.message += "\n  worst pixels (x,y:delta):";
    for (const Worst& w : worst)
      if (w.delta > 0) r.message += fmt::format(" {},{}:{}", w.x, w.y, w.delta);
  }
  if (!r.passed)
    r.message += "\n  delta map (' ' same, '.' within tolerance, ':+#@' <=16/64/128/255):\n" +
                 delta_map(actual, expected, options);
  return r;
}

std::string delta_map(const Image& actual, const Image& expected, const CompareOptions& options, int columns) {
  check_consistent(actual, "actual");
  check_consistent(expected, "expected");
  if (actual.width != expected.width || actual.height != expected.height || actual.width == 0 || columns < 1) return {};
  const int cell_w = (actual.width + std::min(columns, actual.width) - 1) / std::min(columns, actual.width);
  const int cell_h = 2 * cell_w;
  const int cols = (actual.width + cell_w - 1) / cell_w;  // <= columns, and no column past the image
  const int rows = (actual.height + cell_h - 1) / cell_h;
  std::vector<int> cell(static_cast<std::size_t>(cols) * rows, 0);
  for (int y = 0; y < actual.height; ++y) {
    const std::uint8_t* a = actual.row(y);
    const std::uint8_t* e = expected.row(y);
    for (int x = 0; x < actual.width; ++x, a += actual.channels, e += expected.channels) {
      int d = 0;
      for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int{a[c]} - int{e[c]}));
      int& m = cell[static_cast<std::size_t>(y / cell_h) * cols + x / cell_w];
      m = std::max(m, d);
    }
  }
  std::string out;
  for (int j = 0; j < rows; ++j) {
    out += "  |";
    for (int i = 0; i < cols; ++i) {
      const int d = cell[static_cast<std::size_t>(j) * cols + i];
      out += d == 0 ? ' ' : d <= options.max_delta ? '.' : d <= 16 ? ':' : d <= 64 ? '+' : d <= 128 ? '#' : '@';
    }
    out += "|\n";
  }
  if (!out.empty()) out.pop_back();
  return out;
}

Image diff_image(const Image& actual, const Image& expected, const CompareOptions& options) {
  check_consistent(actual, "actual");
  check_consistent(expected, "expected");
  Image out{expected.width, expected.height, 3, {}};
  out.pixels.resize(static_cast<std::size_t>(out.width) * out.height * 3);
  for (int y = 0; y < expected.height; ++y) {
    const std::uint8_t* e = expected.row(y);
    std::uint8_t* o = out.row(y);
    for (int x = 0; x < expected.width; ++x, e += expected.channels, o += 3) {
      int pix_max = 0;
      bool outside = x >= actual.width || y >= actual.height;
      if (!outside) {
        const std::uint8_t* a = actual.row(y) + x * actual.channels;
        for (int c = 0; c < 3; ++c) pix_max = std::max(pix_max, std::abs(int{a[c]} - int{e[c]}));
      }
      if (outside || pix_max > options.max_delta) {
        o[0] = 255, o[1] = 0, o[2] = 0;
      } else if (pix_max > 0) {
        o[0] = 255, o[1] = 150, o[2] = 150;
      } else {
        const int luma = (299 * e[0] + 587 * e[1] + 114 * e[2]) / 1000;
        o[0] = o[1] = o[2] = static_cast<std::uint8_t>(luma / 4);
      }
    }
  }
  return out;
}

}  // namespace gs::render
