// SPDX-License-Identifier: MIT
#include "hardware/vision/track_setup.h"

#include <fmt/format.h>

#include "core/error.h"

namespace gs::hardware::vision {

TrackSetup make_track_setup(const std::string& rig_toml, const Scenario* sc) {
  TrackSetup s;
  s.rig = read_recording_rig(rig_toml);
  if (!s.rig.camera.present)
    throw Error(rig_toml +
                ": no [camera] table: the tracker needs table_corners_px (the image positions of the "
                "table's SW, SE, NE and NW corners)");
  auto& o = s.options;
  o.detector.robot_radius_m = s.rig.robot_radius_m;
  o.detector.polarity = s.rig.camera.robot_polarity;
  o.tracker.robot_radius_m = s.rig.robot_radius_m;
  if (sc) {
    o.object.kind = sc->object.kind;
    o.object.length_m = sc->object.length_m;
    o.object.width_m = sc->object.width_m;
    if (sc->object.kind == gs::ObjectKind::door) {
      o.object.pivot_x_m = sc->object.pivot_x_m;
      o.object.pivot_y_m = sc->object.pivot_y_m;
      o.object.pivot_radius_m = sc->object.pivot_radius_m;
    }
  }
  if (s.rig.object_length_m > 0) {
    if (o.object.kind == gs::ObjectKind::none) o.object.kind = gs::ObjectKind::rectangle;
    o.object.length_m = s.rig.object_length_m;
    o.object.width_m = s.rig.object_width_m;
  }
  if (o.object.kind != gs::ObjectKind::none && !(o.object.length_m > 0 && o.object.width_m > 0))
    throw Error(rig_toml + ": the object needs object_length_m and object_width_m (or --scenario)");
  if (o.object.kind != gs::ObjectKind::none) {
    s.rig.object_length_m = o.object.length_m;
    s.rig.object_width_m = o.object.width_m;
  }
  return s;
}

TrackSetup make_track_setup(const std::string& rig_toml, const std::string& scenario) {
  if (scenario.empty()) return make_track_setup(rig_toml, static_cast<const Scenario*>(nullptr));
  const Scenario sc = load_scenario(scenario, {});
  return make_track_setup(rig_toml, &sc);
}

void fit_image_size(RecordingRig& rig, int w, int h, const std::string& rig_toml, const std::string& source) {
  auto& c = rig.camera;
  if (c.image_width_px > 0 && (c.image_width_px != w || c.image_height_px != h))
    throw Error(
        fmt::format("{}: the video is {}x{}, but {} says camera.image_size_px = [{}, {}] (the corners and "
                    "intrinsics are for that size)",
                    source, w, h, rig_toml, c.image_width_px, c.image_height_px));
  if (c.has_intrinsics && !(c.cx_px > 0 && c.cx_px < w && c.cy_px > 0 && c.cy_px < h))
    throw Error(fmt::format("{}: the principal point ({}, {}) of {} lies outside the video's {}x{} frames", source,
                            c.cx_px, c.cy_px, rig_toml, w, h));
  c.image_width_px = w;
  c.image_height_px = h;
}

std::vector<LightChange> read_light_log(const std::string& path) { return read_light_changes(path); }

}  // namespace gs::hardware::vision
