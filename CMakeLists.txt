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

# Tests (GoogleTest, ctest) and benchmarks (Google Benchmark) can be left out of a build, e.g. for
# packaging: with both OFF neither library is looked for.
option(GS_BUILD_TESTS "Build the test suite (needs GoogleTest)" ON)
option(GS_BUILD_BENCHMARKS "Build globalswarm-bench (needs Google Benchmark)" ON)

include(GNUInstallDirs)
find_package(box2d 2.4 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
# cairo (with FreeType text, PDF, SVG and PNG surfaces), for render's overlays and reports' plots.
find_package(PkgConfig REQUIRED)
pkg_check_modules(GS_CAIRO REQUIRED IMPORTED_TARGET cairo cairo-ft cairo-pdf cairo-svg cairo-png freetype2)
if(GS_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  include(GoogleTest)
endif()
if(GS_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

# gs_add_test(NAME SOURCES... [LIBS ...] [LABELS ...] [DEFINITIONS ...] [DEPENDS ...]
#             [PROPERTIES ...] [GL])
# One gtest binary per test file group; tests are discovered so each case is a ctest. Every test
# is labelled cpu, plus LABELS; GL: a GL test instead (label gl, not cpu), whose main() is the
# shared tests/gl_test_main.cpp (skipped, or failed under GS_REQUIRE_ALL=1, without an OpenGL
# context). DEFINITIONS are compile definitions (e.g. the path of the globalswarm binary, then
# also named in DEPENDS); PROPERTIES are further single-valued properties of every case.
# Nothing is built when GS_BUILD_TESTS is OFF.
function(gs_add_test name)
  if(NOT GS_BUILD_TESTS)
    return()
  endif()
  cmake_parse_arguments(T "GL" "" "SOURCES;LIBS;LABELS;DEFINITIONS;DEPENDS;PROPERTIES" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  if(T_GL)
    target_link_libraries(${name} PRIVATE ${T_LIBS} gs_gl_test_main GTest::gtest)
    set(labels gl ${T_LABELS})
  else()
    target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
    set(labels cpu ${T_LABELS})
  endif()
  if(T_DEFINITIONS)
    target_compile_definitions(${name} PRIVATE ${T_DEFINITIONS})
  endif()
  if(T_DEPENDS)
    add_dependencies(${name} ${T_DEPENDS})
  endif()
  gtest_discover_tests(${name}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    PROPERTIES SKIP_RETURN_CODE 77 ${T_PROPERTIES}
    DISCOVERY_TIMEOUT 60)
  # A list of labels does not survive gtest_discover_tests' PROPERTIES (its layers of list
  # expansion drop the escaped ';', so "cpu;golden" became the label cpu alone). ctest sets them
  # instead, from the discovered names in ${name}_TESTS, in a file it reads after the discovery's.
  set(labels_file ${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake)
  file(WRITE ${labels_file} "if(${name}_TESTS)\n  set_tests_properties(\${${name}_TESTS} PROPERTIES LABELS \"${labels}\")\nendif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${labels_file})
endfunction()

# gs_add_command_test(NAME COMMAND... [LABELS ...] [ENVIRONMENT VAR=VALUE...] [WORKING_DIRECTORY D]
#                     [PROPERTIES ...]):
# a ctest that runs a command (a shell script, a test binary with a filter), labelled LABELS
# (default cpu), skipped on exit 77. PROPERTIES are single-valued test properties (TIMEOUT 60).
# Nothing is added when GS_BUILD_TESTS is OFF.
function(gs_add_command_test name)
  if(NOT GS_BUILD_TESTS)
    return()
  endif()
  cmake_parse_arguments(T "" "WORKING_DIRECTORY" "COMMAND;LABELS;ENVIRONMENT;PROPERTIES" ${ARGN})
  if(NOT T_LABELS)
    set(T_LABELS cpu)
  endif()
  if(NOT T_WORKING_DIRECTORY)
    set(T_WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  endif()
  add_test(NAME ${name} COMMAND ${T_COMMAND} WORKING_DIRECTORY ${T_WORKING_DIRECTORY})
  set_property(TEST ${name} PROPERTY LABELS ${T_LABELS})
  set_property(TEST ${name} PROPERTY SKIP_RETURN_CODE 77)
  if(T_ENVIRONMENT)
    set_property(TEST ${name} PROPERTY ENVIRONMENT ${T_ENVIRONMENT})
  endif()
  if(T_PROPERTIES)
    set_tests_properties(${name} PROPERTIES ${T_PROPERTIES})
  endif()
endfunction()

# gs_add_missing_capability_test(NAME CAPABILITY WHY [LABELS ...]): stands for a test that cannot
# be built because its capability was missing at configure time (no simavr, no MPI): it skips
# (exit 77) saying WHY, or fails under GS_REQUIRE_ALL=1, through tests/capability.sh.
function(gs_add_missing_capability_test name capability why)
  cmake_parse_arguments(T "" "" "LABELS" ${ARGN})
  string(REPLACE ";" "," why "${why}")  # one argument: a ';' would split it
  gs_add_command_test(${name}
    COMMAND sh -c ". \"$0\" && gs_capability_missing \"$1\" \"$2\""
            ${PROJECT_SOURCE_DIR}/tests/capability.sh ${capability} "${why}"
    LABELS ${T_LABELS})
endfunction()

set(GS_SOURCE_DIR ${PROJECT_SOURCE_DIR})
add_subdirectory(core)
add_subdirectory(render)
add_subdirectory(fit)
add_subdirectory(hardware)
add_subdirectory(reports)
if(GS_BUILD_TESTS)
  add_subdirectory(tests)
endif()
add_subdirectory(tests/fuzz)

# The one command-line binary. Each module contributes its commands through an OBJECT
# library (gs_<module>_cli) whose static registrars add them to core's registry.
add_executable(globalswarm core/cli/main.cpp)
target_link_libraries(globalswarm PRIVATE gs_core_cli gs_core CLI11::CLI11)
foreach(mod image render fit hardware vision reports)
  if(TARGET gs_${mod}_cli)
    target_link_libraries(globalswarm PRIVATE gs_${mod}_cli)
  endif()
endforeach()
set_target_properties(globalswarm PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# The binary needs nothing from the source tree at run time (scenarios and figure definitions are
# embedded), so `cmake --install build --prefix P` installs P/bin/globalswarm alone, plus the light
# rig's firmware in P/share/globalswarm/firmware/ when avr-gcc built it (hardware/firmware).
install(TARGETS globalswarm RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Benchmarks (Google Benchmark); each module adds its sources to GS_BENCH_SOURCES.
get_property(bench_sources GLOBAL PROPERTY GS_BENCH_SOURCES)
get_property(bench_libs GLOBAL PROPERTY GS_BENCH_LIBS)
if(GS_BUILD_BENCHMARKS AND bench_sources)
  add_executable(globalswarm-bench ${bench_sources})
  target_link_libraries(globalswarm-bench PRIVATE ${bench_libs} benchmark::benchmark benchmark::benchmark_main)
  set_target_properties(globalswarm-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
  if(GS_SANITIZE OR GS_FUZZ)
    # Not run by `make sanitize` / `make fuzz`: leave it out of their builds.
    set_target_properties(globalswarm-bench PROPERTIES EXCLUDE_FROM_ALL ON)
  endif()
endif()

# The Python package (python/): a pybind11 module, built wherever pybind11 (pybind11-dev) and the
# Python headers (python3-dev) are found, for Debian's /usr/bin/python3 by default (see
# python/CMakeLists.txt). Not in sanitizer or fuzz builds: an instrumented module cannot load
# into a plain interpreter.
if(GS_SANITIZE OR GS_FUZZ)
  set(gs_python_default OFF)
else()
  set(gs_python_default ON)
endif()
option(GS_BUILD_PYTHON "Build the globalswarm Python package (needs pybind11-dev, python3-dev)" ${gs_python_default})
set(GS_PYTHON_BUILT OFF)
if(GS_BUILD_PYTHON)
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the globalswarm module is built and tested for")
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  find_package(pybind11 2.10 CONFIG QUIET)
  if(Python3_FOUND AND pybind11_FOUND)
    message(STATUS "globalswarm Python package: ${Python3_EXECUTABLE} (${Python3_VERSION}), pybind11 ${pybind11_VERSION}")
    add_subdirectory(python)
    set(GS_PYTHON_BUILT ON)
  else()
    message(STATUS "globalswarm Python package: not built (pybind11-dev and python3-dev are needed)")
    gs_add_missing_capability_test(python_module python
      "the Python package was not built: pybind11-dev or python3-dev was missing at configure time" LABELS python)
  endif()
endif()

# `make package`: a Debian package (CPack's DEB generator) of what `cmake --install` installs. The
# shared libraries' packages come from dpkg-shlibdeps; what the binary uses without linking it is
# declared by hand: OSMesa, dlopen()ed for the off-screen frames (EGL surfaceless, the fallback,
# is recommended), the DejaVu fonts that the plots load and the ffmpeg command that encodes the
# videos; avrdude flashes the firmware, mpirun runs sweeps over MPI.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME globalswarm)
set(CPACK_PACKAGE_VENDOR "globalswarm")
set(GS_PACKAGE_CONTACT "globalswarm maintainers <maintainers@globalswarm.invalid>" CACHE STRING
    "The Maintainer field of the Debian package")
set(CPACK_PACKAGE_CONTACT "${GS_PACKAGE_CONTACT}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
string(CONCAT CPACK_PACKAGE_DESCRIPTION
    "Simulates, renders and plots every task of Shahrokhi & Becker, Object Manipulation and Position "
    "Control Using a Swarm With Global Inputs (IEEE CASE 2016), writes an HTML report that tests the "
    "paper's claims over many seeds, fits robot speed and friction to hardware recordings, and drives "
    "the paper's light rig (its firmware is included).")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libosmesa6, fonts-dejavu-core, ffmpeg")
if(GS_PYTHON_BUILT)
  # The module is for this one Python version (its ABI), and the package imports numpy and pandas.
  math(EXPR gs_py_next "${Python3_VERSION_MINOR} + 1")
  string(APPEND CPACK_DEBIAN_PACKAGE_DEPENDS
         ", python3 (>= ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}), python3 (<< ${Python3_VERSION_MAJOR}.${gs_py_next})"
         ", python3-numpy, python3-pandas")
  set(CPACK_DEBIAN_PACKAGE_SUGGESTS "avrdude, openmpi-bin, python3-matplotlib")
endif()
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libegl1, libegl-mesa0, libgl1-mesa-dri")
if(NOT GS_PYTHON_BUILT)
  set(CPACK_DEBIAN_PACKAGE_SUGGESTS "avrdude, openmpi-bin")
endif()
set(CPACK_STRIP_FILES ON)
include(CPack)
