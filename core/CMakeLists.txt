# core: the swarm simulator, statistics, controllers, scenarios, runs, and shared utilities.
configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/core/version.h @ONLY)

add_library(gs_core STATIC
  error.cpp
  atomic_file.cpp
  csv.cpp
  progress.cpp
  cli/registry.cpp
)
target_include_directories(gs_core PUBLIC ${GS_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(gs_core
  PUBLIC fmt::fmt tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json CLI11::CLI11 Threads::Threads
  PRIVATE box2d::box2d)

# Core's own commands (run, scenarios).
add_library(gs_core_cli OBJECT cli/version_command.cpp)
target_link_libraries(gs_core_cli PRIVATE gs_core)

gs_add_test(core_test
  SOURCES csv_test.cpp
  LIBS gs_core)
