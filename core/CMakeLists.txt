# core: the swarm simulator, statistics, controllers, scenarios, runs, and shared utilities.
configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/core/version.h @ONLY)

# The built-in scenarios (core/scenarios/*.toml) are embedded as text.
file(GLOB GS_SCENARIO_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/*.toml)
list(SORT GS_SCENARIO_FILES)
set(GS_BUILTIN_CPP ${CMAKE_CURRENT_BINARY_DIR}/generated/builtin_scenarios.cpp)
add_custom_command(OUTPUT ${GS_BUILTIN_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUT=${GS_BUILTIN_CPP} -DDIR=${CMAKE_CURRENT_SOURCE_DIR}/scenarios
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_scenarios.cmake
  DEPENDS ${GS_SCENARIO_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/embed_scenarios.cmake
  COMMENT "Embedding built-in scenarios")

add_library(gs_core STATIC
  error.cpp
  atomic_file.cpp
  csv.cpp
  html.cpp
  engine_info.cpp
  progress.cpp
  cli/registry.cpp
  scenario_io.cpp
  scenario_validate.cpp
  scenario_warnings.cpp
  toml_parse.cpp
  ${GS_BUILTIN_CPP}
  kilobot.cpp
  physics.cpp
  equalized_position_solver.cpp
  stats.cpp
  controllers/line.cpp
  controllers/pose.cpp
  controllers/pose_steered.cpp
  controllers/tasks.cpp
  controllers/task.cpp
  world.cpp
  outcome.cpp
  run.cpp
  sanity.cpp
  input_limits.cpp
  recording.cpp
  camera_rig.cpp
  calibration.cpp
)
target_include_directories(gs_core PUBLIC ${GS_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
# CLI11 stays out of the library's interface: only the command registry and the gs_<module>_cli
# objects (and main.cpp) include it.
target_link_libraries(gs_core
  PUBLIC fmt::fmt tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE box2d::box2d CLI11::CLI11)

# Core's own commands (run, scenarios, version).
add_library(gs_core_cli OBJECT cli/run_command.cpp cli/version_command.cpp)
target_link_libraries(gs_core_cli PRIVATE gs_core CLI11::CLI11)

# `globalswarm sweep` (core/sweep): gs_sweep and the sweep command in gs_core_cli.
add_subdirectory(sweep)

gs_add_test(core_test
  SOURCES csv_test.cpp html_test.cpp scenario_test.cpp stats_test.cpp world_test.cpp equalized_position_solver_test.cpp controllers/controllers_test.cpp
          controllers/pose_test.cpp controllers/pose_steered_test.cpp random_test.cpp scenario_compat_test.cpp
          equalized_position_solver_cache_test.cpp
  LIBS gs_core box2d::box2d)
gs_add_test(core_run_test
  SOURCES run_test.cpp
  LIBS gs_core)
gs_add_test(core_pose_goals_test
  SOURCES controllers/pose_goals_test.cpp
  LIBS gs_core)

set_property(GLOBAL APPEND PROPERTY GS_BENCH_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/core_bench.cpp)
set_property(GLOBAL APPEND PROPERTY GS_BENCH_LIBS gs_core box2d::box2d)
gs_add_test(core_kilobot_test
  SOURCES kilobot_test.cpp recording_test.cpp camera_rig_test.cpp
  LIBS gs_core)

# The bad-input catalogue: one table-driven test per input kind, beside its parser,
# and the simulation's watch on itself. gs_test_support is the catalogues' shared harness
# (core/testing/bad_input.h), linked by every *_bad_input_test.
if(GS_BUILD_TESTS)
  add_library(gs_test_support STATIC testing/bad_input.cpp)
  target_link_libraries(gs_test_support PUBLIC gs_core GTest::gtest)
endif()
gs_add_test(core_bad_input_test
  SOURCES scenario_bad_input_test.cpp recording_bad_input_test.cpp calibration_bad_input_test.cpp sanity_test.cpp
          toml_parse_test.cpp
  LIBS gs_core gs_test_support)

# `run` and `scenarios` as processes: warnings on stderr, files in the current keys.
gs_add_test(core_scenario_cli_test
  SOURCES cli/scenario_cli_test.cpp
  LIBS gs_core
  DEFINITIONS GS_GLOBALSWARM="$<TARGET_FILE:globalswarm>"
              GS_CLI_TEST_DIR="${CMAKE_CURRENT_BINARY_DIR}/scenario_cli_test"
  DEPENDS globalswarm)

# Interrupted work: run and report killed with SIGKILL leave no half-written file.
gs_add_test(core_kill_test
  SOURCES cli/kill_test.cpp
  LIBS gs_core gs_image
  DEFINITIONS GS_GLOBALSWARM="$<TARGET_FILE:globalswarm>"
  DEPENDS globalswarm)
