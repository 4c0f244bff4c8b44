// SPDX-License-Identifier: MIT
// The main() of every GL test binary (CMake: gs_add_test(... GL), label gl), and the Renderer it
// makes. main() makes one Renderer before any test runs; when no OpenGL context can be had, the
// capability "gl" is missing (tests/capability.h): the binary is skipped (exit 77) saying why, or
// fails under GS_REQUIRE_ALL=1. Listing the tests (gtest discovery) needs no context.
#pragma once

#include <memory>
#include <string>

#include "render/renderer.h"

namespace gs::tests {

/// The binary's one Renderer (llvmpipe prefers one context per thread); made by main().
render::Renderer& test_renderer();

/// GL_RENDERER / GL_VERSION of that renderer, as the manifest records it.
std::string renderer_string();

/// A new Renderer on `backend`, for a test that needs a backend of its own (OSMesa against EGL).
/// When that backend cannot make a context, the capability "gl" is missing (exit 77, or a failure
/// under GS_REQUIRE_ALL=1): call it from a test run on its own (gtest discovery does that).
std::unique_ptr<render::Renderer> renderer_on(render::GlBackend backend);

}  // namespace gs::tests
