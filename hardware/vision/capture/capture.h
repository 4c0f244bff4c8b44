// SPDX-License-Identifier: MIT
// Capture: cv::VideoCapture through the capture module (capture_module.h), loaded on first use.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

struct gs_capture;

namespace gs::hardware::vision {

class Capture {
 public:
  Capture() = default;
  ~Capture();
  Capture(const Capture&) = delete;
  Capture& operator=(const Capture&) = delete;

  /// Opens `spec` with OpenCV backend `api` (cv::CAP_FFMPEG, ...) and open parameters. False when
  /// it cannot be opened; throws gs::Error when the capture module cannot be loaded.
  bool open(const std::string& spec, int api, const std::vector<int>& params = {});
  bool read(cv::Mat& out);
  double get(int prop) const;

  /// True when OpenCV's videoio has backend `api` (cv::CAP_FFMPEG, cv::CAP_V4L2, ...); throws
  /// gs::Error when the capture module cannot be loaded.
  static bool has_backend(int api);

  /// cv::imread(path, flags) / cv::imwrite(path, image) through the module.
  static bool read_image(const std::string& path, int flags, cv::Mat& out);
  static bool write_image(const std::string& path, const cv::Mat& image);

  /// Where the module is looked for: $GS_CAPTURE_MODULE, beside the executable, ../lib/globalswarm/
  /// from it (installed), then the build tree's copy (the tests' binaries).
  static std::vector<std::string> module_paths();

 private:
  gs_capture* c_ = nullptr;
};

}  // namespace gs::hardware::vision
