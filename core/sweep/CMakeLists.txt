# core/sweep: `globalswarm sweep`, many runs over parameter values and seeds, locally or over MPI.
option(GS_WITH_MPI "Build the MPI path of `globalswarm sweep` (Open MPI: libopenmpi-dev)" ON)
if(GS_WITH_MPI)
  set(MPI_CXX_SKIP_MPICXX ON)
  find_package(MPI COMPONENTS C)
endif()

# Everything but the MPI layer, compiled once: gs_sweep adds mpi_on.cpp or mpi_off.cpp, and the
# no-MPI test below adds mpi_off.cpp in every build.
add_library(gs_sweep_objects OBJECT sweep_def.cpp journal.cpp results.cpp executor.cpp sweep.cpp mpi_env.cpp)
target_link_libraries(gs_sweep_objects PUBLIC gs_core)
add_library(gs_sweep STATIC $<TARGET_OBJECTS:gs_sweep_objects>)
target_link_libraries(gs_sweep PUBLIC gs_core)
if(TARGET MPI::MPI_C)
  message(STATUS "globalswarm sweep: MPI support on (${MPI_C_LIBRARIES})")
  target_sources(gs_sweep PRIVATE mpi_on.cpp)
  target_link_libraries(gs_sweep PRIVATE MPI::MPI_C)
  # The C API from C++: keep mpi.h from pulling in the deprecated C++ bindings.
  set_source_files_properties(mpi_on.cpp PROPERTIES COMPILE_DEFINITIONS "OMPI_SKIP_MPICXX=1;MPICH_SKIP_MPICXX=1")
  set(GS_SWEEP_HAVE_MPI ON)
else()
  message(STATUS "globalswarm sweep: MPI support off (GS_WITH_MPI=${GS_WITH_MPI}, MPI C found: ${MPI_C_FOUND})")
  target_sources(gs_sweep PRIVATE mpi_off.cpp)
  set(GS_SWEEP_HAVE_MPI OFF)
endif()
# For other modules' MPI tests (`mpirun -n K globalswarm report`).
set_property(GLOBAL PROPERTY GS_SWEEP_HAVE_MPI ${GS_SWEEP_HAVE_MPI})

# The `sweep` command joins core's commands (gs_core_cli is linked whole into the binary).
target_sources(gs_core_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/sweep_command.cpp)
target_link_libraries(gs_core_cli PUBLIC gs_sweep)

# The build without MPI, tested in every build so that it cannot rot: a local sweep runs, and a
# launch of several ranks (mpirun, srun) is refused with the fix named.
if(GS_SWEEP_HAVE_MPI)
  add_library(gs_sweep_nompi STATIC $<TARGET_OBJECTS:gs_sweep_objects> mpi_off.cpp)
  target_link_libraries(gs_sweep_nompi PUBLIC gs_core)
  gs_add_test(sweep_nompi_test SOURCES sweep_nompi_test.cpp LIBS gs_sweep_nompi)
else()
  gs_add_test(sweep_nompi_test SOURCES sweep_nompi_test.cpp LIBS gs_sweep)
endif()

gs_add_test(sweep_test SOURCES sweep_test.cpp LIBS gs_sweep DEFINITIONS GS_SOURCE_ROOT="${GS_SOURCE_DIR}")

# Tests that run the real binary (jobs 1 vs 2, kill + resume, failing runs, malformed files).
gs_add_test(sweep_cli_test SOURCES sweep_cli_test.cpp LIBS gs_sweep
  DEFINITIONS GS_GLOBALSWARM_BIN="$<TARGET_FILE:globalswarm>" GS_SWEEP_TEST_DIR="${CMAKE_CURRENT_BINARY_DIR}/cli_test"
              GS_SOURCE_ROOT="${GS_SOURCE_DIR}"
  DEPENDS globalswarm)

# The same sweep under `mpirun -n 3` gives the same runs.csv as --jobs 1 (capability mpi: skipped
# without mpirun, or without MPI in the build; a failure then under GS_REQUIRE_ALL=1).
if(GS_SWEEP_HAVE_MPI)
  gs_add_command_test(sweep_mpi3
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/sweep_mpi_test.sh $<TARGET_FILE:globalswarm>
            ${CMAKE_CURRENT_SOURCE_DIR}/testdata/door_small.toml ${CMAKE_CURRENT_BINARY_DIR}/mpi_test
    LABELS mpi
    ENVIRONMENT OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
                OMPI_MCA_hwloc_base_binding_policy=none OMPI_MCA_pml=ob1 MPIEXEC_TIMEOUT=50 ASAN_OPTIONS=detect_leaks=0
    PROPERTIES TIMEOUT 60 PROCESSORS 2)
else()
  gs_add_missing_capability_test(sweep_mpi3 mpi
    "globalswarm was built without MPI (GS_WITH_MPI=${GS_WITH_MPI}, or no Debian libopenmpi-dev)" LABELS mpi)
endif()

set_property(GLOBAL APPEND PROPERTY GS_BENCH_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/sweep_bench.cpp)
set_property(GLOBAL APPEND PROPERTY GS_BENCH_LIBS gs_sweep)

# pose_benchmark.py's table and diagnosis of a small finished pose sweep.
gs_add_command_test(pose_benchmark_script
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/examples/pose_benchmark_test.sh $<TARGET_FILE:globalswarm>
          ${CMAKE_CURRENT_SOURCE_DIR}/examples ${CMAKE_CURRENT_BINARY_DIR}/pose_benchmark_test
  PROPERTIES TIMEOUT 300)

# The bad-input catalogue of sweep files.
gs_add_test(sweep_bad_input_test SOURCES sweep_bad_input_test.cpp LIBS gs_sweep gs_test_support)
