// SPDX-License-Identifier: MIT
// gs::render::GlContext: an off-screen OpenGL 3.3+ core-profile context from OSMesa or from
// EGL surfaceless, chosen at run time.
//
// Why it exists: Debian 12 ships OSMesa, but Mesa 25.1 removed it; EGL with the surfaceless
// platform (EGL_PLATFORM_SURFACELESS_MESA) is the forward-compatible path. Both run llvmpipe and
// give bit-identical pixels, so the choice only matters for availability. The libraries are
// loaded with dlopen (libOSMesa.so.8, libEGL.so.1), so one binary holds both backends without
// linking any GL library (see gl_api.h for why that matters).
//
// A context renders only into framebuffer objects it creates itself; its default framebuffer
// is a token 16x16 buffer. make_current() binds it to the calling thread; the Renderer calls it
// at the start of every frame so several contexts can live in one thread.
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "render/gl_api.h"

namespace gs::render {

enum class GlBackend {
  automatic,  ///< OSMesa if libOSMesa.so.8 loads and gives a context, else EGL surfaceless
  osmesa,
  egl,
};

/// "auto", "osmesa", "egl" -> GlBackend; throws gs::Error for anything else.
GlBackend parse_gl_backend(std::string_view name);
const char* to_string(GlBackend backend);

class GlContext {
 public:
  /// Creates a context. Throws gs::Error saying why when the backend's library is missing or
  /// no core 3.3 context can be had (for `automatic`, after trying both).
  static std::unique_ptr<GlContext> create(GlBackend backend);
  virtual ~GlContext() = default;
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  /// Makes this context current on the calling thread. Throws gs::Error on failure.
  virtual void make_current() = 0;

  const GlApi& gl() const { return gl_; }
  GlBackend backend() const { return backend_; }
  /// GL_RENDERER and GL_VERSION strings, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)", "4.5 (Core Profile) Mesa 22.3.6".
  const std::string& renderer() const { return renderer_; }
  const std::string& version() const { return version_; }

 protected:
  GlContext() = default;
  void finish_setup(GlBackend backend, const GetProcFn& get_proc, const std::string& name);

 private:
  GlApi gl_;
  GlBackend backend_ = GlBackend::osmesa;
  std::string renderer_, version_;
};

}  // namespace gs::render
