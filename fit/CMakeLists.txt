# fit: calibrating the kilobot model to recordings with Ceres (see fit/README.md).
find_package(Ceres 2.1 REQUIRED)

add_library(gs_fit STATIC check.cpp fit.cpp fitted_value.cpp friction_bracket.cpp innovations.cpp object_stage.cpp push_windows.cpp replay_cache.cpp
                   report.cpp robot_stage.cpp tracks.cpp)
target_link_libraries(gs_fit PUBLIC gs_core PRIVATE Ceres::ceres)

add_library(gs_fit_cli OBJECT cli/fit_command.cpp cli/fit_check_command.cpp)
target_link_libraries(gs_fit_cli PRIVATE gs_fit gs_core Ceres::ceres CLI11::CLI11)

gs_add_test(fit_test SOURCES fit_test.cpp LIBS gs_fit)
gs_add_test(fit_check_test SOURCES check_test.cpp LIBS gs_fit)
gs_add_test(fit_bracket_test SOURCES friction_bracket_test.cpp LIBS gs_fit)

set_property(GLOBAL APPEND PROPERTY GS_BENCH_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/fit_bench.cpp)
set_property(GLOBAL APPEND PROPERTY GS_BENCH_LIBS gs_fit)

# `globalswarm fit` as a process on malformed recordings.
gs_add_test(fit_cli_test SOURCES cli/fit_command_test.cpp DEFINITIONS GS_BINARY="$<TARGET_FILE:globalswarm>"
            DEPENDS globalswarm)
