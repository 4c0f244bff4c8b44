// SPDX-License-Identifier: MIT
#include "render/renderer.h"

#include <algorithm>
#include <cstddef>
#include <cstring>

#include "core/error.h"
#include "render/geometry.h"

namespace gs::render {
namespace {

const char* kVertexShader = R"(#version 330 core
uniform vec2 u_size;
layout(location = 0) in vec2 a_pos;
layout(location = 1) in vec4 a_colour;
layout(location = 2) in vec4 a_disc;
out vec4 v_colour;
out vec4 v_disc;
void main() {
  v_colour = a_colour;
  v_disc = a_disc;
  gl_Position = vec4(a_pos.x / u_size.x * 2.0 - 1.0, 1.0 - a_pos.y / u_size.y * 2.0, 0.0, 1.0);
}
)";

// Discs fade over one pixel at the rim: coverage = clamp(r - d + 0.5, 0, 1). This keeps edges
// smooth without `discard` (which MSAA cannot smooth).
const char* kFragmentShader = R"(#version 330 core
in vec4 v_colour;
in vec4 v_disc;
out vec4 frag;
void main() {
  float a = v_colour.a;
  if (v_disc.z > 0.0) {
    float d = length(v_disc.xy);
    a *= clamp(v_disc.z - d + 0.5, 0.0, 1.0);
    if (v_disc.w > 0.0) a *= clamp(d - v_disc.w + 0.5, 0.0, 1.0);
  }
  frag = vec4(v_colour.rgb, a);
}
)";

unsigned compile(const GlApi& gl, GLenum type, const char* src) {
  const GLuint sh = gl.CreateShader(type);
  gl.ShaderSource(sh, 1, &src, nullptr);
  gl.CompileShader(sh);
  GLint ok = 0;
  gl.GetShaderiv(sh, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    gl.GetShaderInfoLog(sh, sizeof log, nullptr, log);
    gl.DeleteShader(sh);
    throw Error(std::string("render: shader compile failed: ") + log);
  }
  return sh;
}

void check_gl(const GlApi& gl, const char* where) {
  const GLenum e = gl.GetError();
  if (e != GL_NO_ERROR) throw Error(std::string("render: OpenGL error ") + std::to_string(e) + " in " + where);
}

}  // namespace

Renderer::Renderer(const RendererOptions& options) : ctx_(GlContext::create(options.backend)) {
  const GlApi& gl = ctx_->gl();
  GLint max_samples = 0;
  gl.GetIntegerv(GL_MAX_SAMPLES, &max_samples);
  samples_ = std::clamp(options.samples, 0, std::max(0, static_cast<int>(max_samples)));
  const GLuint vs = compile(gl, GL_VERTEX_SHADER, kVertexShader);
  const GLuint fs = compile(gl, GL_FRAGMENT_SHADER, kFragmentShader);
  program_ = gl.CreateProgram();
  gl.AttachShader(program_, vs);
  gl.AttachShader(program_, fs);
  gl.LinkProgram(program_);
  gl.DeleteShader(vs);
  gl.DeleteShader(fs);
  GLint ok = 0;
  gl.GetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    gl.GetProgramInfoLog(program_, sizeof log, nullptr, log);
    throw Error(std::string("render: shader link failed: ") + log);
  }
  size_uniform_ = gl.GetUniformLocation(program_, "u_size");
  gl.GenVertexArrays(1, &vao_);
  gl.GenBuffers(1, &vbo_);
  gl.BindVertexArray(vao_);
  gl.BindBuffer(GL_ARRAY_BUFFER, vbo_);
  const auto stride = static_cast<GLsizei>(sizeof(Vertex));
  gl.VertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Vertex, x)));
  gl.VertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Vertex, r)));
  gl.VertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Vertex, u)));
  gl.EnableVertexAttribArray(0);
  gl.EnableVertexAttribArray(1);
  gl.EnableVertexAttribArray(2);
  check_gl(gl, "setup");
}

Renderer::~Renderer() {
  if (!ctx_) return;
  try {
    ctx_->make_current();
    const GlApi& gl = ctx_->gl();
    release_targets();
    if (vbo_ != 0) gl.DeleteBuffers(1, &vbo_);
    if (vao_ != 0) gl.DeleteVertexArrays(1, &vao_);
    if (program_ != 0) gl.DeleteProgram(program_);
  } catch (...) {
    // The context is destroyed next anyway.
  }
}

GlBackend Renderer::backend() const { return ctx_->backend(); }

std::string Renderer::description() const {
  return ctx_->renderer() + " / " + ctx_->version() + " / " + to_string(ctx_->backend()) + " / " +
         std::to_string(samples_) + "x MSAA";
}

void Renderer::release_targets() {
  const GlApi& gl = ctx_->gl();
  if (ms_fbo_ != 0) gl.DeleteFramebuffers(1, &ms_fbo_);
  if (resolve_fbo_ != 0) gl.DeleteFramebuffers(1, &resolve_fbo_);
  if (ms_rb_ != 0) gl.DeleteRenderbuffers(1, &ms_rb_);
  if (resolve_rb_ != 0) gl.DeleteRenderbuffers(1, &resolve_rb_);
  ms_fbo_ = resolve_fbo_ = ms_rb_ = resolve_rb_ = 0;
  fbo_w_ = fbo_h_ = 0;
}

void Renderer::ensure_targets(int w, int h) {
  if (w == fbo_w_ && h == fbo_h_) return;
  release_targets();
  const GlApi& gl = ctx_->gl();
  auto make = [&](unsigned& fbo, unsigned& rb, int samples) {
    gl.GenRenderbuffers(1, &rb);
    gl.BindRenderbuffer(GL_RENDERBUFFER, rb);
    if (samples > 0) {
      gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, w, h);
    } else {
      gl.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
    }
    gl.GenFramebuffers(1, &fbo);
    gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb);
    if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      throw Error("render: framebuffer " + std::to_string(w) + "x" + std::to_string(h) + " incomplete");
    }
  };
  make(ms_fbo_, ms_rb_, samples_);
  make(resolve_fbo_, resolve_rb_, 0);
  check_gl(gl, "framebuffer setup");
  fbo_w_ = w;
  fbo_h_ = h;
}

Image Renderer::render(const Scene& scene, const ViewSettings& view) {
  const ViewTransform t = fit_view(scene, view);
  const std::vector<Vertex> verts = build_geometry(scene, view, t);
  ctx_->make_current();
  const GlApi& gl = ctx_->gl();
  const int w = view.width_px, h = view.height_px;
  ensure_targets(w, h);

  gl.BindFramebuffer(GL_FRAMEBUFFER, ms_fbo_);
  gl.Viewport(0, 0, w, h);
  const Rgb bg = view.palette.floor;  // see build_geometry
  gl.ClearColor(bg.r / 255.0f, bg.g / 255.0f, bg.b / 255.0f, 1.0f);
  gl.Clear(GL_COLOR_BUFFER_BIT);
  gl.Enable(GL_BLEND);
  gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  gl.UseProgram(program_);
  gl.Uniform2f(size_uniform_, static_cast<float>(w), static_cast<float>(h));
  gl.BindVertexArray(vao_);
  gl.BindBuffer(GL_ARRAY_BUFFER, vbo_);
  gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(verts.size() * sizeof(Vertex)), verts.data(), GL_STREAM_DRAW);
  gl.DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(verts.size()));

  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, ms_fbo_);
  gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_);
  gl.BlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo_);
  gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  readback_.resize(static_cast<std::size_t>(w) * h * 4);
  gl.ReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, readback_.data());
  check_gl(gl, "render");

  Image img;
  img.width = w;
  img.height = h;
  img.channels = 3;
  img.pixels.resize(static_cast<std::size_t>(w) * h * 3);
  for (int y = 0; y < h; ++y) {  // GL rows are bottom-up
    const std::uint8_t* src = readback_.data() + static_cast<std::size_t>(h - 1 - y) * w * 4;
    std::uint8_t* dst = img.row(y);
    for (int x = 0; x < w; ++x) {
      dst[3 * x] = src[4 * x];
      dst[3 * x + 1] = src[4 * x + 1];
      dst[3 * x + 2] = src[4 * x + 2];
    }
  }
  draw_overlay(img, scene, view, t);
  return img;
}

}  // namespace gs::render
