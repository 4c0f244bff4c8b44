# gs_plot: line plots on cairo (PNG, SVG, PDF, raster), with the CSV of what they show.
# PkgConfig::GS_CAIRO (cairo, its FreeType, PDF, SVG and PNG parts, freetype2): top-level CMakeLists.txt.

add_library(gs_plot STATIC
  figure.cpp
  ticks.cpp
  utf8.cpp
  render.cpp
  csv_export.cpp
)
target_link_libraries(gs_plot PUBLIC gs_core PRIVATE PkgConfig::GS_CAIRO)

gs_add_test(plot_test
  SOURCES ticks_test.cpp figure_test.cpp render_test.cpp csv_export_test.cpp
  LIBS gs_plot gs_core)

# Pixel golden of a plot with every feature: tests/golden/plot-features/, in the one manifest
# tests/golden/manifest.toml (check_golden's default directory).
gs_add_test(plot_golden_test
  SOURCES plot_golden_test.cpp
  LIBS gs_plot gs_image PkgConfig::GS_CAIRO
  LABELS golden)

set_property(GLOBAL APPEND PROPERTY GS_BENCH_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/plot_bench.cpp)
set_property(GLOBAL APPEND PROPERTY GS_BENCH_LIBS gs_plot)
