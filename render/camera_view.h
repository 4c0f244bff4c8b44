// SPDX-License-Identifier: MIT
// gs::render::CameraView: what the rig's overhead camera sees, drawn on the CPU.
//
// Why it exists: the tracker (hardware/vision) needs footage whose truth is known, and the
// virtual rig needs a camera to stream. The top-down view of render/renderer.h is a diagram;
// this is a photograph of the same state: the table seen through CameraModel (perspective,
// parallax, lens distortion), lit by the rig's eight floodlights (the whole image's brightness
// changes when they switch), kilobots as dark 33 mm cylinders (their height seen from an
// oblique ray) with an LED spot that is lit on most of them, the object as a coloured box (the
// door with its hinge post), optical blur, vignetting and sensor noise. Rays are cast per pixel,
// 3 x 3 samples per pixel where a robot or the object may be, so edges are antialiased; the
// rest of the table is one sample per pixel from a cache that is remade when the lights change.
// A frame is a pure function of (CameraScene, options): the noise is seeded by the frame index.
// Units: metres and table coordinates (core/recording.h's frame), pixels as OpenCV's.
#pragma once

#include <cstdint>
#include <vector>

#include "core/camera_rig.h"
#include "core/kilobot.h"
#include "core/scenario.h"
#include "render/camera_model.h"
#include "render/image/image.h"

namespace gs::render {

/// Reflectances (0..1, linear RGB) and the lighting of the synthetic camera.
struct CameraLook {
  std::array<float, 3> table{0.86f, 0.86f, 0.84f};  ///< whiteboard
  std::array<float, 3> floor{0.18f, 0.17f, 0.16f};  ///< around the table
  std::array<float, 3> robot{0.10f, 0.11f, 0.10f};  ///< the kilobot's top (dark PCB)
  std::array<float, 3> skirt{0.30f, 0.30f, 0.29f};  ///< the table in the robot's shade, seen past its rim
  std::array<float, 3> pivot{0.25f, 0.25f, 0.27f};  ///< the door's hinge post
  float led_fraction = 0.75f;                       ///< robots whose LED is lit (chosen per robot id from the seed)
  double led_radius_m = 0.0018;
  double led_glow_m = 0.0022;  ///< sd of the LED's halo on the robot's top
  float ambient = 0.55f;       ///< room light, in units of the table's irradiance
  float light_power = 9.0f;    ///< one floodlight: power * z / d^3 (d, z in m)
  float exposure = 1.15f;      ///< 255 * exposure * reflectance * irradiance
  float vignetting = 0.25f;    ///< brightness falls by this fraction at the image's corners
  double blur_px = 0.7;        ///< optical blur, Gaussian sd in pixels
  float noise_floor = 1.2f;    ///< sensor noise sd in 8-bit levels: sqrt(floor^2 + shot * level)
  float noise_shot = 0.015f;
  std::uint64_t seed = 1;  ///< LED choice and noise
  int threads = 0;         ///< drawing threads; 0 = one per core (the pixels do not depend on it)
};

/// One frame's state.
struct CameraScene {
  std::vector<gs::Vec2> robots_m;  ///< robot centres; index = id
  bool has_object = false;
  gs::ObjectKind object_kind = gs::ObjectKind::none;
  gs::Vec2 object_m;  ///< the object's centre
  double object_theta_rad = 0;
  unsigned light_mask = 0;  ///< lights on (bit 0 = N ... 7 = NW)
  long frame_index = 0;     ///< seeds the sensor noise
};

/// The table's static contents: sizes and the door's hinge post.
struct CameraGeometry {
  RigDef rig;
  double robot_radius_m = 0.0165;
  double object_length_m = 0, object_width_m = 0;
  gs::Vec2 pivot_m;
  double pivot_radius_m = 0;
};

class CameraView {
 public:
  /// Throws gs::Error when the camera has no image size or the table is not in view.
  CameraView(const CameraRig& camera, const CameraGeometry& geometry, const CameraLook& look = {});
  int width() const { return width_; }
  int height() const { return height_; }
  const CameraModel& model() const { return model_; }
  /// Whether robot `id`'s LED is lit in this footage.
  bool led_on(std::size_t id) const;
  /// Renders one RGB frame.
  Image render(const CameraScene& scene);

 private:
  struct Prim;
  void build_background(unsigned mask);
  float irradiance(double x, double y, double z, unsigned mask) const;
  float table_cover(int x, int y) const;

  CameraRig camera_;
  CameraGeometry geo_;
  CameraLook look_;
  CameraModel model_;
  kilobot::Lights lights_;
  int width_ = 0, height_ = 0;
  std::vector<float> p0_, g_;      // per pixel: footprint on the table, drift per metre of height
  std::vector<float> vignette_;    // per pixel
  std::vector<float> albedo_;      // RGB per pixel: 255 * exposure * vignetting * table or floor reflectance
  std::vector<float> light_maps_;  // per pixel: irradiance of the room light, then of each floodlight
  std::vector<std::array<int, 2>> edge_tiles_;  // tiles the table's edge crosses
  struct Backdrop {
    unsigned mask = 0;
    std::vector<float> irradiance;  // per pixel, on the table's plane
    std::vector<float> radiance;    // RGB per pixel: the empty table under `mask`
    std::vector<float> blurred;     // the same, blurred
    long used = 0;
  };
  static constexpr std::size_t kBackdrops = 3;
  std::vector<Backdrop> backdrops_;
  int current_ = -1;
  long use_clock_ = 0;
  std::vector<float> radiance_;     // RGB per pixel: this frame before the blur
  std::vector<std::size_t> drawn_;  // pixels of radiance_ that differ from the backdrop's
  std::vector<float> frame_, blur_tmp_;
  std::vector<float> noise_;  // standard normal deviates, read at random offsets
};

}  // namespace gs::render
