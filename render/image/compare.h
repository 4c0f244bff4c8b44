// SPDX-License-Identifier: MIT
// The image comparator behind golden tests and `globalswarm compare-images`.
//
// Why it exists: a changed controller, parameter or renderer must show at once whether a frame or
// plot changed, and a failure must explain itself (the model is Magnum's CompareImage): every
// comparison reports the metrics below, and diff_image() shows where the pixels differ.
//
// Pixels are compared in RGB, 8 bits per channel (0-255 units); alpha is dropped.
// For each pixel p and channel c in {R,G,B}: d(p,c) = |actual(p,c) - expected(p,c)|.
//   max_delta       = max over p,c of d(p,c)                               (0-255)
//   differing       = number of pixels p with max_c d(p,c) > 0
//   differing_frac  = differing / (width * height)
//   above           = number of pixels p with max_c d(p,c) > options.max_delta
//   rms             = sqrt( sum_{p,c} d(p,c)^2 / (3 * width * height) )    (0-255, as matplotlib's
//                     calculate_rms on RGB arrays)
// Verdict, in two tiers:
//   1. identical decoded RGB pixels pass at once;
//   2. otherwise pass iff max_delta <= options.max_delta AND differing_frac <= options.max_fraction.
// Images of different size always fail (both sizes are named in the message).
#pragma once

#include <string>

#include "render/image/image.h"

namespace gs::render {

struct CompareOptions {
  int max_delta = 2;            ///< largest tolerated per-channel difference (0-255)
  double max_fraction = 0.001;  ///< largest tolerated fraction of differing pixels (0.001 = 0.1%)
};

struct CompareResult {
  bool passed = false;
  bool identical = false;  ///< tier 1: identical RGB pixels
  bool same_size = false;
  int actual_width = 0, actual_height = 0, expected_width = 0, expected_height = 0;
  double rms = 0;                  ///< RMS of RGB channel differences, 0-255 units
  int max_delta = 0;               ///< largest per-channel difference, 0-255
  int max_x = -1, max_y = -1;      ///< first pixel (raster order, row 0 = top) with max_delta; -1 if none
  int max_channel = -1;            ///< 0=R 1=G 2=B of that largest difference
  long long differing_pixels = 0;  ///< pixels with any RGB difference
  long long above_tolerance = 0;   ///< pixels whose difference exceeds options.max_delta
  double differing_fraction = 0;   ///< differing_pixels / (width*height)
  CompareOptions options;          ///< the tolerances the verdict used
  std::string message;             ///< multi-line human-readable report (verdict + metrics)
};

/// Compares `actual` against `expected` (see the formulas above). Never throws on a mismatch;
/// throws gs::Error only for an internally inconsistent Image (pixels.size() wrong).
CompareResult compare(const Image& actual, const Image& expected, const CompareOptions& options = {});

/// A coarse ASCII map of where the images differ, for logs that cannot show pictures (Magnum style):
/// at most `columns` characters wide, one character per cell of w x 2w pixels showing the cell's
/// largest per-pixel difference: ' ' none, '.' within max_delta, then ':' <= 16, '+' <= 64,
/// '#' <= 128, '@' above. Framed with '|'; empty for images of different size. compare() appends
/// it to the message of a failed comparison.
std::string delta_map(const Image& actual, const Image& expected, const CompareOptions& options = {}, int columns = 48);

/// A diff picture of the size of `expected`, RGB: the expected image faded to grey
/// (grey = 0.25 * luma, i.e. 0-64 of 255, so the picture stays recognisable but dark), with
/// pixels whose difference exceeds options.max_delta in bright red (255,0,0) and pixels that
/// differ within tolerance in pale red (255,150,150). Where the sizes differ, pixels outside the
/// overlap of the two images are marked bright red.
Image diff_image(const Image& actual, const Image& expected, const CompareOptions& options = {});

}  // namespace gs::render
