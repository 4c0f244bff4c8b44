# tests: the cross-module test support (what a test does when a capability is missing, the GL
# tests' main()) and the golden regression tests (frames, contact sheets, simulation states, a
# tolerant trajectory). Baselines: tests/golden/ (see tests/golden/README.md).
# `ctest -L golden` runs them all; GLOBALSWARM_UPDATE_GOLDEN=1 (make golden-update) rewrites them.

# Missing capabilities (GL, simavr, a browser, MPI, ...): skipped, or failed under GS_REQUIRE_ALL=1
# (capability.h; capability.sh for shell tests).
add_library(gs_capability STATIC capability.cpp)
target_include_directories(gs_capability PUBLIC ${GS_SOURCE_DIR})

# The main() of every GL test (gs_add_test(... GL)): one Renderer, or the missing capability "gl".
add_library(gs_gl_test_main STATIC gl_test_main.cpp)
target_link_libraries(gs_gl_test_main PUBLIC gs_render gs_capability GTest::gtest)

# The mechanism itself: the rules (C++), then every kind of capability test run with its
# capability missing (GS_TEST_WITHOUT, and for GL a Mesa that cannot make a core 3.3 context),
# skipped without GS_REQUIRE_ALL and failed, naming it, with GS_REQUIRE_ALL=1.
gs_add_test(capability_test SOURCES capability_test.cpp LIBS gs_capability)
set(firmware_sim_exe none)
if(TARGET hardware_firmware_sim_test)
  set(firmware_sim_exe $<TARGET_FILE:hardware_firmware_sim_test>)
endif()
gs_add_command_test(capability_mechanism
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/capability_test.sh ${PROJECT_SOURCE_DIR}
          $<TARGET_FILE:golden_sheets_test> $<TARGET_FILE:render_gl_test> ${firmware_sim_exe}
  PROPERTIES TIMEOUT 120)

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

# Frames and contact sheets (GL, main() from gl_test_main.cpp): one ctest per scenario / sheet.
add_library(gs_golden_gl STATIC scene_capture.cpp)
target_link_libraries(gs_golden_gl PUBLIC gs_golden_support gs_render gs_gl_test_main)
add_executable(golden_frames_test frame_golden_gl_test.cpp)
target_link_libraries(golden_frames_test PRIVATE gs_golden_gl)
foreach(scenario door orientation translation line pose_naive pose kilobot rig_door)
  gs_add_command_test(golden_frames.${scenario}
    COMMAND golden_frames_test --gtest_filter=Scenarios/FrameGolden.*/${scenario}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    LABELS gl golden)
endforeach()
add_executable(golden_sheets_test sheet_golden_gl_test.cpp)
target_link_libraries(golden_sheets_test PRIVATE gs_golden_gl)
foreach(fig Fig6LineFollowing Fig7NaiveVersusPerpendicular Fig9PoseStages)
  gs_add_command_test(golden_sheets.${fig}
    COMMAND golden_sheets_test --gtest_filter=SheetGolden.${fig}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    LABELS gl golden)
endforeach()

# Plots of Figs. 2, 3, 4, 5 and 8 from --quick runs with the definitions' fixed seeds (CPU, cairo).
gs_add_test(golden_plots_test
  SOURCES plot_golden_test.cpp
  LIBS gs_reports gs_image PkgConfig::GS_CAIRO
  LABELS golden)

# `make install` and `make package` as a user meets them (tests/install_test.sh). Label package:
# `make sanitize` leaves it out, since a .deb is made from the Release build.
gs_add_command_test(install_and_package
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/install_test
  LABELS cpu package
  PROPERTIES TIMEOUT 600)
