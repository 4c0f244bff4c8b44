cmake_minimum_required(VERSION 3.25)
project(globalswarm VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Steering robot swarms with one global input (Shahrokhi & Becker, CASE 2016)")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

# `make sanitize` (build-asan/): AddressSanitizer + UndefinedBehaviorSanitizer, no recovery, so the
# first finding fails the test. -O1 -g after the build type's flags: fast enough, exact stack traces.
option(GS_SANITIZE "Build with -fsanitize=address,undefined" OFF)
if(GS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
                      -O1 -g)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()

# `make fuzz` (build-fuzz/, clang only): libFuzzer targets in tests/fuzz/, one per parser.
option(GS_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only)" OFF)
if(GS_FUZZ AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "GS_FUZZ needs clang (libFuzzer): configure with CC=clang CXX=clang++")
endif()
if(GS_FUZZ)
  # Everything the targets link is instrumented for coverage; only the targets link libFuzzer.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -O1 -g)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()

find_package(box2d 2.4 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(Threads REQUIRED)

enable_testing()
include(GoogleTest)

# gs_add_test(NAME SOURCES... [LIBS ...] [LABELS ...])
# One gtest binary per test file group; tests are discovered so each case is a ctest.
function(gs_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  set(labels cpu)
  if(T_LABELS)
    set(labels ${T_LABELS})
  endif()
  string(REPLACE ";" "\\;" labels_escaped "${labels}")
  gtest_discover_tests(${name}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    PROPERTIES LABELS "${labels_escaped}" SKIP_RETURN_CODE 77
    DISCOVERY_TIMEOUT 60)
endfunction()

set(GS_SOURCE_DIR ${PROJECT_SOURCE_DIR})
add_subdirectory(core)
add_subdirectory(render)
add_subdirectory(fit)
add_subdirectory(hardware)
add_subdirectory(reports)
add_subdirectory(tests)
add_subdirectory(tests/fuzz)

# The one command-line binary. Each module contributes its commands through an OBJECT
# library (gs_<module>_cli) whose static registrars add them to core's registry.
add_executable(globalswarm core/cli/main.cpp)
target_link_libraries(globalswarm PRIVATE gs_core_cli gs_core)
foreach(mod image render fit hardware vision reports)
  if(TARGET gs_${mod}_cli)
    target_link_libraries(globalswarm PRIVATE gs_${mod}_cli)
  endif()
endforeach()
set_target_properties(globalswarm PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# Benchmarks (Google Benchmark); each module adds its sources to GS_BENCH_SOURCES.
get_property(bench_sources GLOBAL PROPERTY GS_BENCH_SOURCES)
get_property(bench_libs GLOBAL PROPERTY GS_BENCH_LIBS)
if(bench_sources)
  add_executable(globalswarm-bench ${bench_sources})
  target_link_libraries(globalswarm-bench PRIVATE ${bench_libs} benchmark::benchmark benchmark::benchmark_main)
  set_target_properties(globalswarm-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
  if(GS_SANITIZE OR GS_FUZZ)
    # Not run by `make sanitize` / `make fuzz`: leave it out of their builds.
    set_target_properties(globalswarm-bench PROPERTIES EXCLUDE_FROM_ALL ON)
  endif()
endif()
