// SPDX-License-Identifier: MIT
// The C interface of the capture module (libgs_vision_capture.so): cv::VideoCapture and image
// files behind a few functions, loaded with dlopen() by capture.cpp the first time one is used.
//
// Why a module: in Debian 12, libopencv-videoio links 244 shared libraries (FFmpeg, GStreamer,
// GDAL via imgcodecs, ...), which the dynamic loader maps at every start of every program that
// links it: 0.3 s for `globalswarm version` on an idle machine and over a second on a loaded one,
// against 0.1 s with only core, imgproc and calib3d. Every command would pay it (and the fake
// firmware's 1 s watchdog noticed). Loaded on demand, only `track` and `validate --tracker
// camera:` pay it. Both sides share libopencv_core, so a cv::Mat crosses the interface as it is.
#pragma once

namespace cv {
class Mat;
}

extern "C" {
struct gs_capture;
/// Opens `spec` with OpenCV's backend `api` and its open parameters (pairs of id, value);
/// nullptr when it cannot be opened.
gs_capture* gs_capture_open(const char* spec, int api, const int* params, int n_params);
/// Reads the next frame into *out; 0 at the end of the stream or on an error.
int gs_capture_read(gs_capture* c, cv::Mat* out);
/// cv::VideoCapture::get.
double gs_capture_get(gs_capture* c, int prop);
void gs_capture_close(gs_capture* c);
/// 1 when OpenCV's videoio has the backend `api` (cv::CAP_FFMPEG, ...), else 0.
int gs_capture_has_backend(int api);
/// cv::imread / cv::imwrite (imgcodecs, which videoio links anyway): 1 on success.
int gs_image_read(const char* path, int flags, cv::Mat* out);
int gs_image_write(const char* path, const cv::Mat* image);
}
