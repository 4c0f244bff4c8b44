# tests: the golden regression tests of issue 5 (frames, contact sheets, simulation states,
# a tolerant trajectory). Baselines: tests/golden/ (see tests/golden/README.md).
# `ctest -L golden` runs them all; GLOBALSWARM_UPDATE_GOLDEN=1 (make golden-update) rewrites them.

add_library(gs_golden_support STATIC
  golden_state.cpp
  golden_scenarios.cpp
  csv_tolerance.cpp
  door_trajectory.cpp
)
target_link_libraries(gs_golden_support PUBLIC gs_core)
target_compile_definitions(gs_golden_support PUBLIC
  GS_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden"
  GS_GOLDEN_WORK="${PROJECT_BINARY_DIR}/golden-work"
  GS_GOLDEN_OUT="${PROJECT_BINARY_DIR}/golden-out")

# Simulation goldens: state hashes and the tolerant door trajectory (CPU).
gs_add_test(golden_sim_test
  SOURCES sim_golden_test.cpp trajectory_golden_test.cpp
  LIBS gs_golden_support
  LABELS golden)

# The one image manifest: every baseline has an entry, every entry its baseline and fields (CPU).
gs_add_test(golden_manifest_test
  SOURCES golden_manifest_test.cpp
  LIBS gs_golden_support gs_image
  LABELS golden)

# The comparison and the measurement behind the trajectory tolerances (CPU, no baseline).
gs_add_test(golden_tolerance_test
  SOURCES trajectory_tolerance_test.cpp golden_state_test.cpp
  LIBS gs_golden_support)

# Frames and contact sheets (GL): one ctest per scenario / sheet, each exits 77 (skipped) when no
# GL context can be had. A plain add_test (not gtest discovery) so the exit code reaches ctest.
add_library(gs_golden_gl STATIC gl_test_main.cpp scene_capture.cpp)
target_link_libraries(gs_golden_gl PUBLIC gs_golden_support gs_render GTest::gtest)
add_executable(golden_frames_test frame_golden_test.cpp)
target_link_libraries(golden_frames_test PRIVATE gs_golden_gl)
foreach(scenario door orientation translation line pose_naive pose kilobot rig_door)
  add_test(NAME golden_frames.${scenario}
    COMMAND golden_frames_test --gtest_filter=Scenarios/FrameGolden.*/${scenario}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(golden_frames.${scenario} PROPERTIES LABELS "gl;golden" SKIP_RETURN_CODE 77)
endforeach()
add_executable(golden_sheets_test sheet_golden_test.cpp)
target_link_libraries(golden_sheets_test PRIVATE gs_golden_gl)
foreach(fig Fig6LineFollowing Fig7NaiveVersusPerpendicular Fig9PoseStages)
  add_test(NAME golden_sheets.${fig}
    COMMAND golden_sheets_test --gtest_filter=SheetGolden.${fig}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(golden_sheets.${fig} PROPERTIES LABELS "gl;golden" SKIP_RETURN_CODE 77)
endforeach()

# Plots of Figs. 2, 3, 4, 5 and 8 from --quick runs with the definitions' fixed seeds (CPU, cairo).
find_package(PkgConfig REQUIRED)
pkg_check_modules(GS_GOLDEN_CAIRO REQUIRED IMPORTED_TARGET cairo)
gs_add_test(golden_plots_test
  SOURCES plot_golden_test.cpp
  LIBS gs_reports gs_image PkgConfig::GS_GOLDEN_CAIRO
  LABELS golden)
