// SPDX-License-Identifier: MIT
#include "render/gl_api.h"

#include "core/error.h"

namespace gs::render {

GlApi load_gl_api(const GetProcFn& get_proc, const std::string& backend_name) {
  GlApi gl;
  auto load = [&](auto& slot, const char* name) {
    void* p = get_proc(name);
    if (p == nullptr) {
      throw Error(backend_name + ": OpenGL entry point '" + name + "' is not available");
    }
    slot = reinterpret_cast<std::remove_reference_t<decltype(slot)>>(p);
  };
#define GS_GL(fn) load(gl.fn, "gl" #fn)
  GS_GL(GetString);
  GS_GL(GetIntegerv);
  GS_GL(GetError);
  GS_GL(Viewport);
  GS_GL(ClearColor);
  GS_GL(Clear);
  GS_GL(Enable);
  GS_GL(Disable);
  GS_GL(BlendFuncSeparate);
  GS_GL(Finish);
  GS_GL(PixelStorei);
  GS_GL(ReadPixels);
  GS_GL(ReadBuffer);
  GS_GL(DrawBuffer);
  GS_GL(GenFramebuffers);
  GS_GL(DeleteFramebuffers);
  GS_GL(BindFramebuffer);
  GS_GL(FramebufferRenderbuffer);
  GS_GL(CheckFramebufferStatus);
  GS_GL(GenRenderbuffers);
  GS_GL(DeleteRenderbuffers);
  GS_GL(BindRenderbuffer);
  GS_GL(RenderbufferStorage);
  GS_GL(RenderbufferStorageMultisample);
  GS_GL(BlitFramebuffer);
  GS_GL(CreateShader);
  GS_GL(ShaderSource);
  GS_GL(CompileShader);
  GS_GL(GetShaderiv);
  GS_GL(GetShaderInfoLog);
  GS_GL(DeleteShader);
  GS_GL(CreateProgram);
  GS_GL(AttachShader);
  GS_GL(BindAttribLocation);
  GS_GL(LinkProgram);
  GS_GL(GetProgramiv);
  GS_GL(GetProgramInfoLog);
  GS_GL(DeleteProgram);
  GS_GL(UseProgram);
  GS_GL(GetUniformLocation);
  GS_GL(Uniform2f);
  GS_GL(GenVertexArrays);
  GS_GL(DeleteVertexArrays);
  GS_GL(BindVertexArray);
  GS_GL(GenBuffers);
  GS_GL(DeleteBuffers);
  GS_GL(BindBuffer);
  GS_GL(BufferData);
  GS_GL(VertexAttribPointer);
  GS_GL(EnableVertexAttribArray);
  GS_GL(DrawArrays);
#undef GS_GL
  return gl;
}

}  // namespace gs::render
