// SPDX-License-Identifier: MIT
// gs::render::Renderer: draws a Scene off-screen and returns an 8-bit RGB image.
//
// Why it exists: it is the one place that talks to OpenGL. It owns its context (no global
// state), renders into a 4x multisample FBO, resolves it with glBlitFramebuffer, reads RGBA
// back, flips the rows to top-down and draws the text overlay with cairo. A frame is a pure
// function of (Scene, ViewSettings): the same input gives the same pixels, and OSMesa and EGL
// give the same pixels (both are llvmpipe). FBOs and buffers are cached between frames and
// re-made when the size changes; that does not affect the output.
//
// Not thread-safe: use one Renderer per thread (or one render thread, as llvmpipe prefers).
#pragma once

#include <memory>
#include <string>

#include "render/gl_context.h"
#include "render/image/image.h"
#include "render/scene.h"
#include "render/view.h"

namespace gs::render {

struct RendererOptions {
  GlBackend backend = GlBackend::automatic;
  int samples = 4;  ///< MSAA samples; capped at GL_MAX_SAMPLES
};

class Renderer {
 public:
  /// Creates the GL context and the shader program. Throws gs::Error when no context can be had.
  explicit Renderer(const RendererOptions& options = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Renders one frame (RGB, view.width_px x view.height_px), overlay text included.
  Image render(const Scene& scene, const ViewSettings& view);

  GlBackend backend() const;
  int samples() const { return samples_; }
  /// e.g. "llvmpipe (LLVM 15.0.6, 256 bits) / 4.5 (Core Profile) Mesa 22.3.6"
  std::string description() const;

 private:
  void ensure_targets(int w, int h);
  void release_targets();

  std::unique_ptr<GlContext> ctx_;
  int samples_ = 4;
  unsigned program_ = 0, vao_ = 0, vbo_ = 0;
  int size_uniform_ = -1;
  unsigned ms_fbo_ = 0, ms_rb_ = 0, resolve_fbo_ = 0, resolve_rb_ = 0;
  int fbo_w_ = 0, fbo_h_ = 0;
  std::vector<std::uint8_t> readback_;
};

/// Draws the text band and the scene's overlay lines onto an RGB image with cairo, font pinned
/// to "DejaVu Sans" (Debian fonts-dejavu-core), grey antialiasing, no hinting: deterministic.
void draw_overlay(Image& image, const Scene& scene, const ViewSettings& view, const ViewTransform& t);

/// Draws one text label with a light box behind it at pixel (x, y) = top-left (contact sheets).
void draw_label(Image& image, const std::string& text, double x_px, double y_px, double font_px);

}  // namespace gs::render
