// SPDX-License-Identifier: MIT
// The shared Renderer of a GL golden test binary, and its main(): exit 77 (ctest: skipped) when
// no GL context can be made, before any test runs.
#pragma once

#include "render/renderer.h"

namespace gs::tests {

/// The binary's one Renderer (llvmpipe prefers one context per thread); made by main().
render::Renderer& test_renderer();

/// GL_RENDERER / GL_VERSION of that renderer, as the manifest records it.
std::string renderer_string();

}  // namespace gs::tests
