# python: the `globalswarm` Python package (pybind11). `make build` puts it in build/python/, so
# that `PYTHONPATH=build/python python3 -c 'import globalswarm'` works; `cmake --install` puts it
# in GS_PYTHON_INSTALL_DIR under the prefix (Debian's dist-packages layout, also in the .deb).
#
# The interpreter: Debian's /usr/bin/python3 when it exists (python3-numpy and python3-pandas are
# Debian packages for it), else the one CMake finds; -DPython3_EXECUTABLE=... chooses another. The
# module is built for it and the tests run with it: an extension module loads only into the
# interpreter (version and ABI) it was built for.

set(GS_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/globalswarm)
set(GS_PYTHON_FILES __init__.py _scenario.py _run.py _world.py _images.py _fit.py controllers.py
                    __init__.pyi controllers.pyi py.typed)

# The static libraries the module links are built position-independent. Debian's GCC makes
# position-independent executables anyway (-fPIE), so the binary's code hardly changes;
# -fno-semantic-interposition keeps GCC inlining and calling the libraries' own functions
# directly, as it does without -fPIC (BENCHMARKS.md: the CLI's speed is unchanged).
foreach(lib gs_core gs_image gs_render gs_fit)
  set_target_properties(${lib} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_compile_options(${lib} PRIVATE -fno-semantic-interposition)
endforeach()

find_package(Ceres 2.1 REQUIRED)  # fit_bindings.cpp initialises its logging (glog, through Ceres)

pybind11_add_module(gs_python_core MODULE
  src/module.cpp
  src/scenario_bindings.cpp
  src/world_bindings.cpp
  src/run_bindings.cpp
  src/controller_bindings.cpp
  src/image_bindings.cpp
  src/fit_bindings.cpp
  src/errors.cpp)
target_include_directories(gs_python_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(gs_python_core PRIVATE gs_core gs_render gs_image gs_fit Ceres::ceres)
set_target_properties(gs_python_core PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${GS_PYTHON_PACKAGE_DIR})

# The pure-Python part of the package, copied next to the module on every build.
set(copied)
foreach(f ${GS_PYTHON_FILES})
  add_custom_command(OUTPUT ${GS_PYTHON_PACKAGE_DIR}/${f}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/globalswarm/${f}
            ${GS_PYTHON_PACKAGE_DIR}/${f}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/globalswarm/${f})
  list(APPEND copied ${GS_PYTHON_PACKAGE_DIR}/${f})
endforeach()
add_custom_target(gs_python_files ALL DEPENDS ${copied})
add_dependencies(gs_python_core gs_python_files)

set(GS_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "Where `cmake --install` puts the globalswarm package, relative to the prefix")
install(TARGETS gs_python_core LIBRARY DESTINATION ${GS_PYTHON_INSTALL_DIR}/globalswarm)
foreach(f ${GS_PYTHON_FILES})
  install(FILES globalswarm/${f} DESTINATION ${GS_PYTHON_INSTALL_DIR}/globalswarm)
endforeach()

# Tests (pytest, label python; make sanitize leaves the label out): one ctest per test file, run
# by the module's interpreter from the source tree with PYTHONPATH=build/python. Without numpy,
# pandas or pytest they skip (fail with GS_REQUIRE_ALL=1), through tests/capability.sh.
if(GS_BUILD_TESTS)
  file(GLOB GS_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  list(SORT GS_PYTHON_TESTS)
  foreach(t ${GS_PYTHON_TESTS})
    get_filename_component(stem ${t} NAME_WE)
    set(labels python)
    if(stem MATCHES "render")
      list(APPEND labels gl)
    endif()
    gs_add_command_test(python_${stem}
      COMMAND sh -c ". \"$0\" && gs_require python \"$1 with numpy, pandas and pytest (python3-numpy python3-pandas python3-pytest)\" \"$1\" -c 'import numpy, pandas, pytest' && exec \"$1\" -m pytest -q -p no:cacheprovider \"$2\""
              ${PROJECT_SOURCE_DIR}/tests/capability.sh ${Python3_EXECUTABLE} ${t}
      LABELS ${labels}
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
      ENVIRONMENT PYTHONPATH=${PROJECT_BINARY_DIR}/python
                  GS_GLOBALSWARM=$<TARGET_FILE:globalswarm>
                  GS_TEST_TMP=${CMAKE_CURRENT_BINARY_DIR}/test-tmp/${stem}
                  GS_BUILD_DIR=${PROJECT_BINARY_DIR}
                  MPLBACKEND=Agg
                  PYTHONDONTWRITEBYTECODE=1
      PROPERTIES TIMEOUT 300)
  endforeach()
endif()
