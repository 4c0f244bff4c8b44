// SPDX-License-Identifier: MIT
#include "hardware/vision/capture/capture_module.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <opencv2/videoio/registry.hpp>
#include <vector>

struct gs_capture {
  cv::VideoCapture cap;
};

extern "C" {

gs_capture* gs_capture_open(const char* spec, int api, const int* params, int n_params) {
  try {
    auto* c = new gs_capture;
    const std::vector<int> p(params, params + (n_params > 0 ? n_params : 0));
    if (!c->cap.open(spec, api, p)) {
      delete c;
      return nullptr;
    }
    return c;
  } catch (...) {  // OpenCV throws cv::Exception for some bad sources: that is "cannot open"
    return nullptr;
  }
}

int gs_capture_read(gs_capture* c, cv::Mat* out) {
  try {
    return c->cap.read(*out) && !out->empty() ? 1 : 0;
  } catch (...) {
    return 0;
  }
}

double gs_capture_get(gs_capture* c, int prop) {
  try {
    return c->cap.get(prop);
  } catch (...) {
    return 0;
  }
}

void gs_capture_close(gs_capture* c) { delete c; }

int gs_capture_has_backend(int api) {
  try {
    return cv::videoio_registry::hasBackend(cv::VideoCaptureAPIs(api)) ? 1 : 0;
  } catch (...) {
    return 0;
  }
}

int gs_image_read(const char* path, int flags, cv::Mat* out) {
  try {
    *out = cv::imread(path, flags);
    return out->empty() ? 0 : 1;
  } catch (...) {
    return 0;
  }
}

int gs_image_write(const char* path, const cv::Mat* image) {
  try {
    return cv::imwrite(path, *image) ? 1 : 0;
  } catch (...) {
    return 0;
  }
}
}
