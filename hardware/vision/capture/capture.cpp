// SPDX-License-Identifier: MIT
#include "hardware/vision/capture/capture.h"

#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>

#include "core/error.h"
#include "hardware/vision/capture/capture_module.h"

namespace gs::hardware::vision {
namespace {

struct Module {
  decltype(&gs_capture_open) open = nullptr;
  decltype(&gs_capture_read) read = nullptr;
  decltype(&gs_capture_get) get = nullptr;
  decltype(&gs_capture_close) close = nullptr;
  decltype(&gs_capture_has_backend) has_backend = nullptr;
  decltype(&gs_image_read) imread = nullptr;
  decltype(&gs_image_write) imwrite = nullptr;
};

const Module& module() {
  static Module m;
  static std::string error;
  static std::once_flag once;
  std::call_once(once, [] {
    std::string tried;
    for (const auto& path : Capture::module_paths()) {
      if (!std::filesystem::exists(path)) continue;
      void* h = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
      if (!h) {
        tried += std::string("; ") + ::dlerror();
        continue;
      }
      m.open = reinterpret_cast<decltype(m.open)>(::dlsym(h, "gs_capture_open"));
      m.read = reinterpret_cast<decltype(m.read)>(::dlsym(h, "gs_capture_read"));
      m.get = reinterpret_cast<decltype(m.get)>(::dlsym(h, "gs_capture_get"));
      m.close = reinterpret_cast<decltype(m.close)>(::dlsym(h, "gs_capture_close"));
      m.has_backend = reinterpret_cast<decltype(m.has_backend)>(::dlsym(h, "gs_capture_has_backend"));
      m.imread = reinterpret_cast<decltype(m.imread)>(::dlsym(h, "gs_image_read"));
      m.imwrite = reinterpret_cast<decltype(m.imwrite)>(::dlsym(h, "gs_image_write"));
      if (m.open && m.read && m.get && m.close && m.has_backend && m.imread && m.imwrite) return;
      m = Module{};
      tried += "; " + path + ": not a globalswarm capture module";
    }
    error = "video capture: cannot load libgs_vision_capture.so (OpenCV videoio; looked in";
    for (const auto& p : Capture::module_paths()) error += " " + p;
    error += ")" + tried;
  });
  if (!m.open) throw Error(error);
  return m;
}

}  // namespace

std::vector<std::string> Capture::module_paths() {
  std::vector<std::string> out;
  if (const char* env = std::getenv("GS_CAPTURE_MODULE")) out.push_back(env);
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    out.push_back((exe.parent_path() / "libgs_vision_capture.so").string());
    out.push_back((exe.parent_path() / ".." / "lib" / "globalswarm" / "libgs_vision_capture.so").string());
  }
#ifdef GS_CAPTURE_MODULE_PATH
  out.push_back(GS_CAPTURE_MODULE_PATH);  // the build tree's, for the tests' binaries
#endif
  return out;
}

Capture::~Capture() {
  if (c_) module().close(c_);
}

bool Capture::open(const std::string& spec, int api, const std::vector<int>& params) {
  const Module& m = module();
  if (c_) m.close(c_);
  c_ = m.open(spec.c_str(), api, params.data(), int(params.size()));
  return c_ != nullptr;
}

bool Capture::read(cv::Mat& out) { return c_ && module().read(c_, &out) == 1; }

double Capture::get(int prop) const { return c_ ? module().get(c_, prop) : 0.0; }

bool Capture::has_backend(int api) { return module().has_backend(api) == 1; }

bool Capture::read_image(const std::string& path, int flags, cv::Mat& out) {
  return module().imread(path.c_str(), flags, &out) == 1;
}

bool Capture::write_image(const std::string& path, const cv::Mat& image) {
  return module().imwrite(path.c_str(), &image) == 1;
}

}  // namespace gs::hardware::vision
