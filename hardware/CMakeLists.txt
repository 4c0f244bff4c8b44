# hardware: the light rig's firmware, the host serial driver, `globalswarm lights`, tracker input.
add_subdirectory(firmware)

# ---- host library: serial transport, light rig driver, fake firmware, tracker input ------------
add_library(gs_hardware STATIC
  light_mask.cpp
  serial_port.cpp
  light_rig.cpp
  fake_firmware.cpp
  signal_guard.cpp
  tracker.cpp
  tracker_input.cpp
  tracker_server.cpp
  tracker_fifo.cpp
  virtual_table.cpp
  camera_stream.cpp
  lockstep.cpp
  light_program.cpp
  validate.cpp
  validate_summary.cpp)
target_include_directories(gs_hardware PUBLIC ${GS_SOURCE_DIR})
target_link_libraries(gs_hardware PUBLIC gs_core gs_hardware_protocol Threads::Threads PRIVATE gs_render util)

# `globalswarm lights`
add_library(gs_hardware_cli OBJECT cli/lights_command.cpp cli/validate_command.cpp cli/virtual_rig_command.cpp)
target_link_libraries(gs_hardware_cli PRIVATE gs_hardware gs_core CLI11::CLI11)
# The OBJECT library's users (the globalswarm binary) need gs_hardware too.
target_link_libraries(gs_hardware_cli INTERFACE gs_hardware)

gs_add_test(hardware_test
  SOURCES light_mask_test.cpp light_program_test.cpp light_rig_test.cpp tracker_test.cpp tracker_server_test.cpp tracker_fifo_test.cpp
          signal_guard_test.cpp
          virtual_table_test.cpp
  LIBS gs_hardware)

# The command line, run as a process against the fake firmware.
gs_add_test(hardware_cli_test
  SOURCES cli/lights_command_test.cpp cli/test_process.cpp
  LIBS gs_hardware
  DEFINITIONS GS_BINARY="$<TARGET_FILE:globalswarm>"
  DEPENDS globalswarm)

set_property(GLOBAL APPEND PROPERTY GS_BENCH_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/light_rig_bench.cpp)
set_property(GLOBAL APPEND PROPERTY GS_BENCH_LIBS gs_hardware)

# ---- firmware-in-the-loop (simavr; capability "simavr": skipped without it, failed then under
# GS_REQUIRE_ALL=1) --------------------------------------------------------------------------
find_path(GS_SIMAVR_INCLUDE sim_avr.h PATH_SUFFIXES simavr)
find_library(GS_SIMAVR_LIB simavr)
if(GS_BUILD_TESTS AND GS_SIMAVR_INCLUDE AND GS_SIMAVR_LIB)
  add_executable(hardware_firmware_sim_test
    firmware/sim/avr_sim.cpp
    firmware/sim/firmware_sim_test.cpp)
  target_compile_definitions(hardware_firmware_sim_test PRIVATE GS_FIRMWARE_ELF="${GS_FIRMWARE_ELF}")
  target_include_directories(hardware_firmware_sim_test PRIVATE ${GS_SIMAVR_INCLUDE}/..)
  target_link_libraries(hardware_firmware_sim_test PRIVATE gs_hardware gs_capability ${GS_SIMAVR_LIB} GTest::gtest
                                                           Threads::Threads)
  if(TARGET gs_firmware)
    add_dependencies(hardware_firmware_sim_test gs_firmware)
  endif()
  gs_add_command_test(hardware_firmware_sim COMMAND hardware_firmware_sim_test LABELS simavr hardware
                      PROPERTIES TIMEOUT 60)
elseif(GS_BUILD_TESTS)
  message(STATUS "hardware: simavr (libsimavr-dev) not found: the firmware-in-the-loop test is skipped")
  gs_add_missing_capability_test(hardware_firmware_sim simavr "libsimavr-dev was not found at configure time"
                                 LABELS simavr hardware)
endif()

# `globalswarm validate` and `globalswarm virtual-rig` as processes (the closed loop end to end).
gs_add_test(hardware_validate_test
  SOURCES cli/validate_command_test.cpp cli/test_process.cpp
  LIBS gs_hardware
  DEFINITIONS GS_BINARY="$<TARGET_FILE:globalswarm>"
  DEPENDS globalswarm)

# The lock-step closed loop and light programs as processes, and `globalswarm fit` on their recordings.
gs_add_test(hardware_lockstep_test
  SOURCES cli/lockstep_test.cpp cli/test_process.cpp
  LIBS gs_hardware
  DEFINITIONS GS_BINARY="$<TARGET_FILE:globalswarm>"
  DEPENDS globalswarm)

# The bad-input catalogues of the tracker stream and of the firmware's replies.
gs_add_test(hardware_bad_input_test
  SOURCES tracker_bad_input_test.cpp light_rig_bad_input_test.cpp
  LIBS gs_hardware util)
add_subdirectory(vision)
