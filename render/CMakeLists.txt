# render: off-screen frames (OSMesa / EGL), videos, contact sheets.
# render/image/ is the PNG and image-comparison library (its own CMakeLists.txt).
add_subdirectory(image)

# No GL library is linked: OSMesa and EGL are dlopen()ed at run time and every GL call goes
# through a function table (render/gl_api.h). Only the headers are needed at build time.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

add_library(gs_render STATIC
  gl_api.cpp
  gl_context.cpp
  view.cpp
  geometry.cpp
  overlay.cpp
  renderer.cpp
)
target_link_libraries(gs_render PUBLIC gs_core PRIVATE PkgConfig::CAIRO ${CMAKE_DL_LIBS})
if(TARGET gs_image)
  target_link_libraries(gs_render PUBLIC gs_image)
endif()

# GL tests: each exits 77 (skipped) when no GL context can be made.
gs_add_test(render_gl_test
  SOURCES renderer_test.cpp
  LIBS gs_render
  LABELS gl)
