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
target_link_libraries(gs_reports PUBLIC gs_plot gs_core)

# The `figure` and `figures` commands of the globalswarm binary.
add_library(gs_reports_cli OBJECT cli/figure_command.cpp)
# PUBLIC: the binary that links the objects also needs gs_reports itself.
target_link_libraries(gs_reports_cli PUBLIC gs_reports)

gs_add_test(reports_test
  SOURCES figure_def_test.cpp figure_build_test.cpp figure_run_test.cpp
  LIBS gs_reports gs_image)

# Broken figure definitions fail the command with a message naming the file, line and key.
add_test(NAME reports_figure_cli
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/figure_cli_test.sh $<TARGET_FILE:globalswarm>
          ${CMAKE_CURRENT_BINARY_DIR}/figure_cli_test)
set_tests_properties(reports_figure_cli PROPERTIES LABELS cpu)
