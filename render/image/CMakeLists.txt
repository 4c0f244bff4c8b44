# render/image: PNG I/O, pixel hashing, the image comparator and the golden-image machinery.
find_package(PNG REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)

add_library(gs_image STATIC
  png.cpp
  pixel_hash.cpp
  compare.cpp
  golden.cpp
  golden_manifest.cpp
  golden_report.cpp
)
# Default locations for check_golden(): baselines in the source tree, failure outputs in the build tree.
set_source_files_properties(golden.cpp PROPERTIES COMPILE_DEFINITIONS
  "GS_GOLDEN_DIR=\"${PROJECT_SOURCE_DIR}/tests/golden\";GS_GOLDEN_OUT_DEFAULT=\"${PROJECT_BINARY_DIR}/golden-out\"")
target_link_libraries(gs_image PUBLIC gs_core PRIVATE PNG::PNG OpenSSL::Crypto)

# `globalswarm compare-images`
add_library(gs_image_cli OBJECT compare_images_command.cpp)
target_link_libraries(gs_image_cli PRIVATE gs_image CLI11::CLI11)
# The object library's users (the globalswarm binary) must also link gs_image.
target_link_libraries(gs_image_cli INTERFACE gs_image)

gs_add_test(image_png_test
  SOURCES png_test.cpp
  LIBS gs_image PNG::PNG)
gs_add_test(image_compare_test
  SOURCES compare_test.cpp
  LIBS gs_image)
gs_add_test(image_golden_test
  SOURCES golden_test.cpp
  LIBS gs_image)

# The CLI test runs the real binary on PNGs it writes itself.
gs_add_test(image_cli_test
  SOURCES compare_images_command_test.cpp
  LIBS gs_image
  DEFINITIONS GS_GLOBALSWARM_EXE="$<TARGET_FILE:globalswarm>"
  DEPENDS globalswarm)
gs_add_test(image_diff_golden_test
  SOURCES diff_image_golden_test.cpp
  LIBS gs_image
  LABELS golden)

set_property(GLOBAL APPEND PROPERTY GS_BENCH_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/compare_bench.cpp)
set_property(GLOBAL APPEND PROPERTY GS_BENCH_LIBS gs_image)

# The bad-input catalogue of PNG files.
gs_add_test(image_png_bad_input_test
  SOURCES png_bad_input_test.cpp
  LIBS gs_image gs_test_support)
