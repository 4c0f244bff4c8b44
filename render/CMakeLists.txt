# render: off-screen frames (OSMesa / EGL), videos, contact sheets.
# render/image/ is the PNG and image-comparison library (its own CMakeLists.txt).
add_subdirectory(image)

# No GL library is linked: OSMesa and EGL are dlopen()ed at run time and every GL call goes
# through a function table (render/gl_api.h). Only the headers are needed at build time.
# cairo (PkgConfig::GS_CAIRO) is looked up once, in the top-level CMakeLists.txt.
find_package(PNG REQUIRED)

add_library(gs_render STATIC
  gl_api.cpp
  gl_context.cpp
  view.cpp
  geometry.cpp
  overlay.cpp
  renderer.cpp
  run_scene.cpp
  frame_png.cpp
  png_pool.cpp
  video.cpp
  sheet.cpp
  # from a run (live World or saved folder) to scenes
  run_source.cpp
  run_reader.cpp
  live_frames.cpp
  # the overhead camera's view (synthetic footage for the tracker) and the raw-frame ffmpeg pipe
  camera_model.cpp
  camera_view.cpp
  camera_footage.cpp
  video_pipe.cpp
)
target_link_libraries(gs_render PUBLIC gs_core gs_image Threads::Threads PRIVATE PkgConfig::GS_CAIRO PNG::PNG Eigen3::Eigen ${CMAKE_DL_LIBS})

# `globalswarm render` and the `run --frames` extension.
add_library(gs_render_cli OBJECT cli/render_command.cpp cli/run_frames.cpp cli/camera_render.cpp)
target_link_libraries(gs_render_cli PRIVATE gs_render CLI11::CLI11)
target_link_libraries(gs_render_cli INTERFACE gs_render)

gs_add_test(render_cpu_test
  SOURCES frame_png_test.cpp renderer_test.cpp
  LIBS gs_render)

# GL tests (*_gl_test.cpp, label gl, main() from tests/gl_test_main.cpp): skipped without an
# OpenGL context, failed then under GS_REQUIRE_ALL=1.
gs_add_test(render_gl_test
  SOURCES renderer_gl_test.cpp
  LIBS gs_render
  GL)

gs_add_test(render_run_test
  SOURCES run_reader_test.cpp
  LIBS gs_render)
gs_add_test(render_live_replay_test
  SOURCES live_replay_gl_test.cpp
  LIBS gs_render
  GL)

# The command tests run the real binary.
gs_add_test(render_cli_test
  SOURCES cli/render_command_test.cpp
  DEFINITIONS GS_GLOBALSWARM_EXE="$<TARGET_FILE:globalswarm>"
  DEPENDS globalswarm)
gs_add_test(render_cli_gl_test
  SOURCES cli/render_command_gl_test.cpp
  LIBS gs_render
  DEFINITIONS GS_GLOBALSWARM_EXE="$<TARGET_FILE:globalswarm>"
  DEPENDS globalswarm
  GL)

set_property(GLOBAL APPEND PROPERTY GS_BENCH_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/render_bench.cpp
                                                 ${CMAKE_CURRENT_SOURCE_DIR}/camera_view_bench.cpp)
set_property(GLOBAL APPEND PROPERTY GS_BENCH_LIBS gs_render)
