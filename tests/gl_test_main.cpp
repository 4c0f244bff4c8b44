// SPDX-License-Identifier: MIT
#include "tests/gl_test_main.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <memory>

#include "core/error.h"
#include "tests/capability.h"

namespace gs::tests {

namespace {
// Owned by main() for the life of the process; tests only borrow it.
render::Renderer* g_renderer = nullptr;

// A Renderer on `backend`, or nullptr and the reason in `why`.
std::unique_ptr<render::Renderer> try_renderer(render::GlBackend backend, std::string& why) {
  try {
    render::RendererOptions o;
    o.backend = backend;
    return std::make_unique<render::Renderer>(o);
  } catch (const Error& e) {
    why = std::string(render::to_string(backend)) + " backend: " + e.what();
    return nullptr;
  }
}
}  // namespace

render::Renderer& test_renderer() { return *g_renderer; }

std::string renderer_string() { return test_renderer().description(); }

std::unique_ptr<render::Renderer> renderer_on(render::GlBackend backend) {
  std::unique_ptr<render::Renderer> r;
  require_capability("gl", [&] {
    std::string why;
    r = try_renderer(backend, why);
    return why;
  });
  return r;
}

}  // namespace gs::tests

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  if (GTEST_FLAG_GET(list_tests)) return RUN_ALL_TESTS();  // discovery: no context needed
  std::unique_ptr<gs::render::Renderer> renderer = gs::tests::renderer_on(gs::render::GlBackend::automatic);
  gs::tests::g_renderer = renderer.get();
  std::printf("renderer: %s (%s)\n", renderer->description().c_str(), gs::render::to_string(renderer->backend()));
  const int rc = RUN_ALL_TESTS();
  gs::tests::g_renderer = nullptr;
  return rc;
}
