// SPDX-License-Identifier: MIT
#include "tests/gl_test_main.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <memory>

#include "core/error.h"

namespace gs::tests {

namespace {
// Owned by main() for the life of the process; tests only borrow it.
render::Renderer* g_renderer = nullptr;
}  // namespace

render::Renderer& test_renderer() { return *g_renderer; }

std::string renderer_string() { return test_renderer().description(); }

}  // namespace gs::tests

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  std::unique_ptr<gs::render::Renderer> renderer;
  try {
    renderer = std::make_unique<gs::render::Renderer>();
  } catch (const gs::Error& e) {
    std::fprintf(stderr, "skipped: no OpenGL context: %s\n", e.what());
    return 77;
  }
  gs::tests::g_renderer = renderer.get();
  std::printf("renderer: %s (%s)\n", renderer->description().c_str(), gs::render::to_string(renderer->backend()));
  const int rc = RUN_ALL_TESTS();
  gs::tests::g_renderer = nullptr;
  return rc;
}
