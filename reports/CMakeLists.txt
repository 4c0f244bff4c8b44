# reports: the plotting module (plot/), figure definitions (figures/*.toml) and the commands
# that render them.
add_subdirectory(plot)

# The figure definitions are embedded as text, so the binary works from any directory.
file(GLOB GS_FIGURE_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/figures/*.toml)
list(SORT GS_FIGURE_FILES)
set(GS_BUILTIN_FIGURES_CPP ${CMAKE_CURRENT_BINARY_DIR}/generated/builtin_figures.cpp)
add_custom_command(OUTPUT ${GS_BUILTIN_FIGURES_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUT=${GS_BUILTIN_FIGURES_CPP} -DDIR=${CMAKE_CURRENT_SOURCE_DIR}/figures
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_figures.cmake
  DEPENDS ${GS_FIGURE_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/embed_figures.cmake
  COMMENT "Embedding figure definitions")

add_library(gs_reports STATIC
  figure_def.cpp
  run_table.cpp
  figure_build.cpp
  figure_run.cpp
  ${GS_BUILTIN_FIGURES_CPP}
)
target_link_libraries(gs_reports PUBLIC gs_plot gs_core gs_sweep)

# The report (`globalswarm report`): all figures, the claims table, contact sheets, videos and
# index.html. The discrepancies table is embedded at configure time.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/discrepancies.toml)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/discrepancies.toml GS_DISCREPANCIES_TOML)
configure_file(discrepancies.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/discrepancies.cpp @ONLY)
add_library(gs_report STATIC
  claims.cpp
  report.cpp
  sheet_figure.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/generated/discrepancies.cpp
)
target_link_libraries(gs_report PUBLIC gs_reports gs_render PRIVATE box2d::box2d PkgConfig::GS_CAIRO)

# The `figure`, `figures` and `report` commands of the globalswarm binary.
# sweep_plots.cpp: the plots of `globalswarm sweep` (a core/sweep ResultWriter).
add_library(gs_reports_cli OBJECT cli/figure_command.cpp cli/report_command.cpp sweep_plots.cpp)
# PUBLIC: the binary that links the objects also needs the libraries themselves.
target_link_libraries(gs_reports_cli PUBLIC gs_reports gs_report PRIVATE CLI11::CLI11)

gs_add_test(reports_test
  SOURCES figure_def_test.cpp figure_build_test.cpp figure_run_test.cpp run_table_test.cpp
  LIBS gs_reports gs_image)

# Contact-sheet definitions (kind = "sheet"): their times from made-up runs (CPU).
gs_add_test(reports_sheet_test
  SOURCES sheet_figure_test.cpp
  LIBS gs_report)

# Every contact-sheet definition renders (GL: skipped without an OpenGL context, failed then
# under GS_REQUIRE_ALL=1).
gs_add_test(reports_sheet_gl_test
  SOURCES sheet_figure_gl_test.cpp
  LIBS gs_report gs_image
  PROPERTIES TIMEOUT 300
  GL)

# The bad-input catalogue of figure definitions.
gs_add_test(reports_figure_bad_input_test
  SOURCES figure_def_bad_input_test.cpp
  LIBS gs_reports gs_test_support)

# Broken figure definitions fail the command with a message naming the file, line and key.
gs_add_command_test(reports_figure_cli
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/figure_cli_test.sh $<TARGET_FILE:globalswarm>
          ${CMAKE_CURRENT_BINARY_DIR}/figure_cli_test)

# The report, once, in quick mode (a fixture); the tests below check that one output: the HTML
# refers only to files that exist, the claims equal those recomputed from the written runs and
# change when a run does, and (label browser, capability browser) headless Chromium loads every
# image without a console error.
set(GS_REPORT_TEST_DIR ${CMAKE_CURRENT_BINARY_DIR}/report_quick_out)
gs_add_command_test(reports_report_quick
  COMMAND $<TARGET_FILE:globalswarm> report --quick --quiet --out ${GS_REPORT_TEST_DIR}
  PROPERTIES FIXTURES_SETUP gs_report_quick TIMEOUT 300)

gs_add_test(report_test
  SOURCES report_test.cpp
  LIBS gs_report gs_image gs_capability
  PROPERTIES FIXTURES_REQUIRED gs_report_quick ENVIRONMENT GS_REPORT_DIR=${GS_REPORT_TEST_DIR})

gs_add_command_test(reports_report_browser
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/report_browser_test.sh ${GS_REPORT_TEST_DIR}
  LABELS browser
  PROPERTIES FIXTURES_REQUIRED gs_report_quick TIMEOUT 120)

# The report's wall time, full and --quick, against its targets (180 s, 60 s).
set_property(GLOBAL APPEND PROPERTY GS_BENCH_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/report_bench.cpp)
set_property(GLOBAL APPEND PROPERTY GS_BENCH_LIBS gs_report)

# The plots of `globalswarm sweep` (sweep_plots.cpp, registered as a core/sweep ResultWriter).
gs_add_test(reports_sweep_plots_test SOURCES sweep_plots_test.cpp sweep_plots.cpp LIBS gs_reports)
