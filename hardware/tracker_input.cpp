// SPDX-License-Identifier: MIT
#include "hardware/tracker_input.h"

#include "core/error.h"

namespace gs::hardware {
namespace {

CameraInputFactory& camera_factory() {
  static CameraInputFactory f = nullptr;
  return f;
}

class LinesInput : public TrackerInput {
 public:
  LinesInput(const std::string& spec, const TrackerOptions& o) : source_(spec, o) {}
  TrackerSource::Status next(TrackerFrame& out, double timeout_s) override { return source_.next(out, timeout_s); }
  const TrackerStats& stats() const override { return source_.stats(); }

 private:
  TrackerSource source_;
};

}  // namespace

void register_camera_input(CameraInputFactory factory) { camera_factory() = factory; }

std::unique_ptr<TrackerInput> open_tracker_input(const std::string& spec, const TrackerOptions& options,
                                                 const std::string& rig_toml, const Scenario& scenario) {
  if (spec.rfind("camera:", 0) == 0) {
    if (!camera_factory())
      throw Error("--tracker " + spec + ": this globalswarm was built without the camera tracker (OpenCV)");
    if (rig_toml.empty()) throw Error("--tracker " + spec + ": give --rig rig.toml (its [camera] table)");
    CameraInputSpec c;
    c.source = spec.substr(7);
    c.rig_toml = rig_toml;
    c.scenario = &scenario;
    c.clock_s = options.clock_s;
    if (c.source.empty()) throw Error("--tracker camera:SOURCE: the source is empty");
    return camera_factory()(c);
  }
  return std::make_unique<LinesInput>(spec, options);
}

}  // namespace gs::hardware
