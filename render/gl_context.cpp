// SPDX-License-Identifier: MIT
#include "render/gl_context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <dlfcn.h>

#include <cstdint>
#include <vector>

#include "core/error.h"

namespace gs::render {
namespace {

// The few OSMesa declarations we need, from GL/osmesa.h (not included: it pulls in GL/gl.h,
// which clashes with GL/glcorearb.h).
using OSMesaContext = struct osmesa_context*;
using OSMesaProc = void (*)();
using PfnOSMesaCreateContextAttribs = OSMesaContext (*)(const int* attribs, OSMesaContext share);
using PfnOSMesaDestroyContext = void (*)(OSMesaContext);
using PfnOSMesaMakeCurrent = GLboolean (*)(OSMesaContext, void* buffer, GLenum type, GLsizei w, GLsizei h);
using PfnOSMesaGetProcAddress = OSMesaProc (*)(const char* name);
constexpr int kOsmesaFormat = 0x22, kOsmesaRgba = 0x1908, kOsmesaDepthBits = 0x30, kOsmesaStencilBits = 0x31,
              kOsmesaAccumBits = 0x32, kOsmesaProfile = 0x33, kOsmesaCoreProfile = 0x34, kOsmesaMajor = 0x36,
              kOsmesaMinor = 0x37;
constexpr int kTokenSize = 16;

// RTLD_NODELETE: Mesa's drivers register exit handlers; unloading them while the process runs
// is not safe, and the libraries are reference-counted anyway.
void* open_library(const char* name, std::string& why) {
  void* h = dlopen(name, RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE);
  if (h == nullptr) {
    const char* e = dlerror();
    why = e != nullptr ? e : name;
  }
  return h;
}

template <class Fn>
Fn symbol(void* lib, const char* name, const char* backend) {
  void* p = dlsym(lib, name);
  if (p == nullptr) throw Error(std::string(backend) + ": symbol '" + name + "' not found");
  return reinterpret_cast<Fn>(p);
}

class OsMesaContext final : public GlContext {
 public:
  OsMesaContext() {
    std::string why;
    void* lib = open_library("libOSMesa.so.8", why);
    if (lib == nullptr) throw Error("OSMesa: cannot load libOSMesa.so.8 (Debian libosmesa6): " + why);
    auto create = symbol<PfnOSMesaCreateContextAttribs>(lib, "OSMesaCreateContextAttribs", "OSMesa");
    destroy_ = symbol<PfnOSMesaDestroyContext>(lib, "OSMesaDestroyContext", "OSMesa");
    make_current_ = symbol<PfnOSMesaMakeCurrent>(lib, "OSMesaMakeCurrent", "OSMesa");
    auto get_proc = symbol<PfnOSMesaGetProcAddress>(lib, "OSMesaGetProcAddress", "OSMesa");
    const int attribs[] = {kOsmesaFormat,
                           kOsmesaRgba,
                           kOsmesaDepthBits,
                           0,
                           kOsmesaStencilBits,
                           0,
                           kOsmesaAccumBits,
                           0,
                           kOsmesaProfile,
                           kOsmesaCoreProfile,
                           kOsmesaMajor,
                           3,
                           kOsmesaMinor,
                           3,
                           0};
    ctx_ = create(attribs, nullptr);
    if (ctx_ == nullptr) throw Error("OSMesa: OSMesaCreateContextAttribs(core 3.3) failed");
    token_.assign(static_cast<std::size_t>(kTokenSize) * kTokenSize * 4, 0);
    make_current();
    finish_setup(
        GlBackend::osmesa, [get_proc](const char* n) { return reinterpret_cast<void*>(get_proc(n)); }, "OSMesa");
  }
  ~OsMesaContext() override {
    if (ctx_ != nullptr) destroy_(ctx_);
  }
  void make_current() override {
    if (!make_current_(ctx_, token_.data(), GL_UNSIGNED_BYTE, kTokenSize, kTokenSize)) {
      throw Error("OSMesa: OSMesaMakeCurrent failed");
    }
  }

 private:
  OSMesaContext ctx_ = nullptr;
  PfnOSMesaDestroyContext destroy_ = nullptr;
  PfnOSMesaMakeCurrent make_current_ = nullptr;
  std::vector<std::uint8_t> token_;
};

class EglContext final : public GlContext {
 public:
  EglContext() {
    std::string why;
    void* lib = open_library("libEGL.so.1", why);
    if (lib == nullptr) throw Error("EGL: cannot load libEGL.so.1 (Debian libegl1): " + why);
    auto get_proc = symbol<PFNEGLGETPROCADDRESSPROC>(lib, "eglGetProcAddress", "EGL");
    auto initialize = symbol<PFNEGLINITIALIZEPROC>(lib, "eglInitialize", "EGL");
    auto bind_api = symbol<PFNEGLBINDAPIPROC>(lib, "eglBindAPI", "EGL");
    auto create_context = symbol<PFNEGLCREATECONTEXTPROC>(lib, "eglCreateContext", "EGL");
    auto query_string = symbol<PFNEGLQUERYSTRINGPROC>(lib, "eglQueryString", "EGL");
    destroy_ = symbol<PFNEGLDESTROYCONTEXTPROC>(lib, "eglDestroyContext", "EGL");
    make_current_ = symbol<PFNEGLMAKECURRENTPROC>(lib, "eglMakeCurrent", "EGL");
    get_current_ = symbol<PFNEGLGETCURRENTCONTEXTPROC>(lib, "eglGetCurrentContext", "EGL");
    auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(get_proc("eglGetPlatformDisplayEXT"));
    if (get_platform_display == nullptr) throw Error("EGL: eglGetPlatformDisplayEXT is not available");
    dpy_ = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (dpy_ == EGL_NO_DISPLAY) throw Error("EGL: no surfaceless (EGL_PLATFORM_SURFACELESS_MESA) display");
    EGLint major = 0, minor = 0;
    if (!initialize(dpy_, &major, &minor)) throw Error("EGL: eglInitialize on the surfaceless display failed");
    const char* ext = query_string(dpy_, EGL_EXTENSIONS);
    std::string exts = ext != nullptr ? ext : "";
    for (const char* need : {"EGL_KHR_no_config_context", "EGL_KHR_surfaceless_context"}) {
      if (exts.find(need) == std::string::npos) throw Error(std::string("EGL: display lacks ") + need);
    }
    if (!bind_api(EGL_OPENGL_API)) throw Error("EGL: eglBindAPI(EGL_OPENGL_API) failed");
    const EGLint attribs[] = {
        EGL_CONTEXT_MAJOR_VERSION,           3,       EGL_CONTEXT_MINOR_VERSION, 3, EGL_CONTEXT_OPENGL_PROFILE_MASK,
        EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    ctx_ = create_context(dpy_, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attribs);
    if (ctx_ == EGL_NO_CONTEXT) throw Error("EGL: eglCreateContext(core 3.3, no config) failed");
    make_current();
    finish_setup(
        GlBackend::egl, [get_proc](const char* n) { return reinterpret_cast<void*>(get_proc(n)); }, "EGL");
  }
  // The display is not terminated: EGL displays are per-process singletons shared by every
  // context on them, and terminating it would break other live renderers.
  ~EglContext() override {
    if (ctx_ == EGL_NO_CONTEXT) return;
    if (get_current_() == ctx_) make_current_(dpy_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    destroy_(dpy_, ctx_);
  }
  void make_current() override {
    if (!make_current_(dpy_, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx_)) throw Error("EGL: eglMakeCurrent failed");
  }

 private:
  EGLDisplay dpy_ = EGL_NO_DISPLAY;
  EGLContext ctx_ = EGL_NO_CONTEXT;
  PFNEGLDESTROYCONTEXTPROC destroy_ = nullptr;
  PFNEGLMAKECURRENTPROC make_current_ = nullptr;
  PFNEGLGETCURRENTCONTEXTPROC get_current_ = nullptr;
};

}  // namespace

GlBackend parse_gl_backend(std::string_view name) {
  if (name == "auto") return GlBackend::automatic;
  if (name == "osmesa") return GlBackend::osmesa;
  if (name == "egl") return GlBackend::egl;
  throw Error("unknown GL backend '" + std::string(name) + "' (expected auto, osmesa or egl)");
}

const char* to_string(GlBackend backend) {
  switch (backend) {
    case GlBackend::automatic:
      return "auto";
    case GlBackend::osmesa:
      return "osmesa";
    case GlBackend::egl:
      return "egl";
  }
  return "?";
}

void GlContext::finish_setup(GlBackend backend, const GetProcFn& get_proc, const std::string& name) {
  backend_ = backend;
  gl_ = load_gl_api(get_proc, name);
  auto str = [&](GLenum e) {
    const GLubyte* s = gl_.GetString(e);
    return s != nullptr ? std::string(reinterpret_cast<const char*>(s)) : std::string();
  };
  renderer_ = str(GL_RENDERER);
  version_ = str(GL_VERSION);
  if (version_.empty()) throw Error(name + ": glGetString(GL_VERSION) returned nothing (no working GL)");
}

std::unique_ptr<GlContext> GlContext::create(GlBackend backend) {
  switch (backend) {
    case GlBackend::osmesa:
      return std::make_unique<OsMesaContext>();
    case GlBackend::egl:
      return std::make_unique<EglContext>();
    case GlBackend::automatic: {
      try {
        return std::make_unique<OsMesaContext>();
      } catch (const Error& osmesa_error) {
        try {
          return std::make_unique<EglContext>();
        } catch (const Error& egl_error) {
          throw Error(std::string("no OpenGL context: ") + osmesa_error.what() + "; " + egl_error.what());
        }
      }
    }
  }
  throw Error("invalid GL backend");
}

}  // namespace gs::render
