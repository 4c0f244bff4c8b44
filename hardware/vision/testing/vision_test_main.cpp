// SPDX-License-Identifier: MIT
// The main() of the vision tests: the capability "opencv" (OpenCV's capture module loads and its
// videoio has the FFmpeg backend, which decodes the footage) and, for the tests that encode
// footage (GS_VISION_TEST_NEEDS_FFMPEG), the capability "ffmpeg" (the ffmpeg command). Without
// one the tests skip, or fail under GS_REQUIRE_ALL=1 (tests/capability.h).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <opencv2/videoio.hpp>
#include <sstream>
#include <string>

#include "core/error.h"
#include "hardware/vision/capture/capture.h"
#include "tests/capability.h"

namespace {

std::string opencv_problem() {
  try {
    if (!gs::hardware::vision::Capture::has_backend(cv::CAP_FFMPEG))
      return "OpenCV's videoio has no FFmpeg backend (Debian libopencv-videoio406)";
  } catch (const gs::Error& e) {
    return e.what();
  }
  return "";
}

// The ffmpeg command on PATH, as render's VideoPipe runs it.
std::string ffmpeg_problem() {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "/usr/bin:/bin");
  for (std::string d; std::getline(dirs, d, ':');)
    if (!d.empty() && ::access((d + "/ffmpeg").c_str(), X_OK) == 0) return "";
  return "no ffmpeg command on PATH (Debian package ffmpeg)";
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  if (GTEST_FLAG_GET(list_tests)) return RUN_ALL_TESTS();  // discovery needs neither
  gs::tests::require_capability("opencv", opencv_problem);
#ifdef GS_VISION_TEST_NEEDS_FFMPEG
  gs::tests::require_capability("ffmpeg", ffmpeg_problem);
#endif
  return RUN_ALL_TESTS();
}
