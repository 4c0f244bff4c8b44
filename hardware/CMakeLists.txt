# hardware: the light rig's firmware, the host serial driver, `globalswarm lights`, tracker input.
add_subdirectory(firmware)

# ---- firmware-in-the-loop (simavr) ------------------------------------------------------------
find_path(GS_SIMAVR_INCLUDE sim_avr.h PATH_SUFFIXES simavr)
find_library(GS_SIMAVR_LIB simavr)
if(GS_SIMAVR_INCLUDE AND GS_SIMAVR_LIB)
  add_executable(hardware_firmware_sim_test
    firmware/sim/avr_sim.cpp
    firmware/sim/firmware_sim_test.cpp)
  target_compile_definitions(hardware_firmware_sim_test PRIVATE GS_FIRMWARE_ELF="${GS_FIRMWARE_ELF}")
  target_include_directories(hardware_firmware_sim_test PRIVATE ${GS_SIMAVR_INCLUDE}/..)
  target_link_libraries(hardware_firmware_sim_test PRIVATE gs_core ${GS_SIMAVR_LIB} GTest::gtest Threads::Threads)
  if(TARGET gs_firmware)
    add_dependencies(hardware_firmware_sim_test gs_firmware)
  endif()
  add_test(NAME hardware_firmware_sim COMMAND hardware_firmware_sim_test)
  set_tests_properties(hardware_firmware_sim PROPERTIES SKIP_RETURN_CODE 77 LABELS "simavr;hardware" TIMEOUT 60)
else()
  message(STATUS "hardware: simavr (libsimavr-dev) not found: the firmware-in-the-loop test is skipped")
  add_test(NAME hardware_firmware_sim COMMAND sh -c "echo 'simavr (libsimavr-dev) not installed: skipped'; exit 77")
  set_tests_properties(hardware_firmware_sim PROPERTIES SKIP_RETURN_CODE 77 LABELS "simavr;hardware")
endif()
