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

# One file embedded as a function NAME() declared in reports/HEADER (embed_text.cmake).
function(gs_embed_text FILE NAME HEADER OUT_VAR)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/generated/${NAME}.cpp)
  add_custom_command(OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -DIN=${CMAKE_CURRENT_SOURCE_DIR}/${FILE} -DOUT=${out} -DNAME=${NAME} -DHEADER=${HEADER}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_text.cmake
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${FILE} ${CMAKE_CURRENT_SOURCE_DIR}/embed_text.cmake
    COMMENT "Embedding reports/${FILE}")
  set(${OUT_VAR} ${out} PARENT_SCOPE)
endfunction()
# The claims' reference numbers and the table of differences between the paper, the original
# simulations and globalswarm.
gs_embed_text(reference_values.toml reference_values_toml reference_values.h GS_REFERENCE_VALUES_CPP)
gs_embed_text(discrepancies.toml discrepancies_toml discrepancies.h GS_DISCREPANCIES_CPP)
# The pose benchmark's sweep file: the report runs the first of its goals itself (pose_benchmark.h).
gs_embed_text(../core/sweep/examples/pose_benchmark.toml pose_benchmark_toml pose_benchmark.h GS_POSE_BENCHMARK_CPP)

add_library(gs_reports STATIC
  figure_def.cpp
  figure_def_panels.cpp
  figure_def_sheet.cpp
  toml_reader.cpp
  run_table.cpp
  figure_build.cpp
  figure_run.cpp
  reference_values.cpp
  discrepancies.cpp
  ${GS_BUILTIN_FIGURES_CPP}
  ${GS_REFERENCE_VALUES_CPP}
  ${GS_DISCREPANCIES_CPP}
)
target_link_libraries(gs_reports PUBLIC gs_plot gs_core gs_sweep)

# The report (`globalswarm report`): all figures, the claims table, contact sheets, videos and
# index.html.
# Boost.Math (header-only, Debian libboost-dev): the t and normal quantiles of claim_stats.cpp.
find_package(Boost 1.74 REQUIRED)

add_library(gs_report STATIC
  claims.cpp
  claim_figures.cpp
  claim_stats.cpp
  original_comparison.cpp
  run_readback.cpp
  report.cpp
  report_plan.cpp
  report_media.cpp
  report_mpi.cpp
  report_html.cpp
  pose_benchmark.cpp
  pose_benchmark_map.cpp
  sheet_figure.cpp
  ${GS_POSE_BENCHMARK_CPP}
)
target_link_libraries(gs_report PUBLIC gs_reports gs_render PRIVATE PkgConfig::GS_CAIRO Boost::headers)

# The `figure`, `figures` and `report` commands of the globalswarm binary.
# sweep_plots.cpp: the plots of `globalswarm sweep` (a core/sweep ResultWriter).
add_library(gs_reports_cli OBJECT cli/figure_command.cpp cli/report_command.cpp cli/discrepancies_command.cpp
  sweep_plots.cpp)
# PUBLIC: the binary that links the objects also needs the libraries themselves.
target_link_libraries(gs_reports_cli PUBLIC gs_reports gs_report PRIVATE CLI11::CLI11)

gs_add_test(reports_test
  SOURCES figure_def_test.cpp figure_build_test.cpp figure_run_test.cpp run_table_test.cpp discrepancies_test.cpp
  LIBS gs_reports gs_image)

# The claims' statistics (intervals, verdict rules, the bootstrap of an optimum) against values
# worked out by hand.
gs_add_test(reports_claim_stats_test
  SOURCES claim_stats_test.cpp
  LIBS gs_report)

# The reference values of the claims (and the claim runs they give: gs_report).
gs_add_test(reports_reference_values_test
  SOURCES reference_values_test.cpp
  LIBS gs_report)

# docs/discrepancies.md is `globalswarm discrepancies` of the current reports/discrepancies.toml
# (the README links it). `cmake --build build --target discrepancies_md` rewrites it.
add_test(NAME reports_discrepancies_md
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/discrepancies_md_test.sh $<TARGET_FILE:globalswarm>
          ${PROJECT_SOURCE_DIR}/docs/discrepancies.md ${CMAKE_CURRENT_BINARY_DIR}/discrepancies_md_test)
set_tests_properties(reports_discrepancies_md PROPERTIES LABELS cpu)
add_custom_target(discrepancies_md
  COMMAND $<TARGET_FILE:globalswarm> discrepancies --out ${PROJECT_SOURCE_DIR}/docs/discrepancies.md
  COMMENT "Writing docs/discrepancies.md from reports/discrepancies.toml" VERBATIM)
add_dependencies(discrepancies_md globalswarm)

# The pose benchmark's table and map from a small sweep the test runs (4 short runs) and from
# hand-written runs.csv files; the report's subset of the benchmark's goals.
gs_add_test(reports_pose_benchmark_test
  SOURCES pose_benchmark_test.cpp
  LIBS gs_report)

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

# `report --pose-benchmark` with folders that are not finished benchmark sweeps: exit code 2, a
# message naming the folder or file, nothing written.
gs_add_command_test(reports_report_cli
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/report_cli_test.sh $<TARGET_FILE:globalswarm>
          ${CMAKE_CURRENT_BINARY_DIR}/report_cli_test)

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

# `mpirun -n 2 globalswarm report --quick` (rank 0 writes the report, rank 1 runs the simulations)
# gives the same claims.json and figure CSVs as the fixture's report without MPI (capability mpi:
# skipped without mpirun or without MPI in the build; a failure then under GS_REQUIRE_ALL=1).
get_property(GS_REPORT_HAVE_MPI GLOBAL PROPERTY GS_SWEEP_HAVE_MPI)
if(GS_REPORT_HAVE_MPI)
  gs_add_command_test(reports_report_mpi2
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/report_mpi_test.sh $<TARGET_FILE:globalswarm> ${GS_REPORT_TEST_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/report_mpi_test
    LABELS mpi
    ENVIRONMENT OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
                OMPI_MCA_hwloc_base_binding_policy=none OMPI_MCA_pml=ob1 MPIEXEC_TIMEOUT=590 ASAN_OPTIONS=detect_leaks=0
    PROPERTIES FIXTURES_REQUIRED gs_report_quick TIMEOUT 600 PROCESSORS 2)
else()
  gs_add_missing_capability_test(reports_report_mpi2 mpi
    "globalswarm was built without MPI (GS_WITH_MPI=${GS_WITH_MPI}, or no Debian libopenmpi-dev)" LABELS mpi)
endif()

# The report's wall time, full and --quick, against its targets (600 s, 60 s on the 2-core machine).
set_property(GLOBAL APPEND PROPERTY GS_BENCH_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/report_bench.cpp)
set_property(GLOBAL APPEND PROPERTY GS_BENCH_LIBS gs_report)

# The plots of `globalswarm sweep` (sweep_plots.cpp, registered as a core/sweep ResultWriter).
gs_add_test(reports_sweep_plots_test SOURCES sweep_plots_test.cpp sweep_plots.cpp LIBS gs_reports)
