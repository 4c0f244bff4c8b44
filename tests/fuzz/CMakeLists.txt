# tests/fuzz: one libFuzzer target per parser (GS_FUZZ=ON, clang: `make fuzz`), and the replay
# test, built by every compiler, that runs each target's seed corpus and regression inputs in the
# normal suite. See README.md.
set(GS_FUZZ_TARGETS scenario_toml sweep_toml figure_toml recording_csv tracker_lines rig_replies
                    firmware_commands png_reader)
# What each target's parser lives in (only that is compiled for a target).
set(GS_FUZZ_LIBS_scenario_toml gs_core)
set(GS_FUZZ_LIBS_sweep_toml gs_sweep)
set(GS_FUZZ_LIBS_figure_toml gs_reports)
set(GS_FUZZ_LIBS_recording_csv gs_core)
set(GS_FUZZ_LIBS_tracker_lines gs_hardware)
set(GS_FUZZ_LIBS_rig_replies gs_hardware)
set(GS_FUZZ_LIBS_firmware_commands gs_hardware_protocol)
set(GS_FUZZ_LIBS_png_reader gs_image)

set(fuzz_sources scratch.cpp)
set(fuzz_libs "")
foreach(t ${GS_FUZZ_TARGETS})
  list(APPEND fuzz_sources ${t}_fuzz.cpp)
  list(APPEND fuzz_libs ${GS_FUZZ_LIBS_${t}})
endforeach()
list(REMOVE_DUPLICATES fuzz_libs)

add_library(gs_fuzz_targets STATIC ${fuzz_sources})
target_include_directories(gs_fuzz_targets PUBLIC ${GS_SOURCE_DIR})
target_link_libraries(gs_fuzz_targets PUBLIC ${fuzz_libs})

gs_add_test(fuzz_replay_test
  SOURCES fuzz_replay_test.cpp
  LIBS gs_fuzz_targets
  DEFINITIONS GS_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

if(GS_FUZZ)
  foreach(t ${GS_FUZZ_TARGETS})
    add_executable(${t}_fuzz libfuzzer_main.cpp scratch.cpp ${t}_fuzz.cpp)
    target_include_directories(${t}_fuzz PRIVATE ${GS_SOURCE_DIR})
    target_compile_definitions(${t}_fuzz PRIVATE GS_FUZZ_ENTRY=${t})
    target_link_libraries(${t}_fuzz PRIVATE ${GS_FUZZ_LIBS_${t}})
    target_link_options(${t}_fuzz PRIVATE -fsanitize=fuzzer)
    set_target_properties(${t}_fuzz PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
    list(APPEND fuzz_exes ${t}_fuzz)
  endforeach()
  add_custom_target(gs_fuzz DEPENDS ${fuzz_exes})
endif()
