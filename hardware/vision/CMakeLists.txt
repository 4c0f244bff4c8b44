# hardware/vision: the overhead camera tracker (`globalswarm track`, `globalswarm camera-calibrate`,
# `validate --tracker camera:SOURCE`). The one target of the project that links OpenCV.
#
# Debian 12's component packages (libopencv-{core,imgproc,imgcodecs,videoio,calib3d}-dev) ship
# headers and libraries but no CMake config: OpenCVConfig.cmake is in libopencv-dev, which also
# pulls contrib, dnn and viz (VTK). So the config is used when present, else the components are
# found directly. The assignment between frames uses LEMON's weighted matching (liblemon-dev).
set(GS_VISION_MODULES core imgproc calib3d imgcodecs videoio)
find_package(OpenCV 4 QUIET COMPONENTS ${GS_VISION_MODULES})
if(OpenCV_FOUND)
  set(GS_OPENCV_LIBS opencv_core opencv_imgproc opencv_calib3d)
  set(GS_OPENCV_CAPTURE_LIBS opencv_core opencv_imgcodecs opencv_videoio)
  set(GS_OPENCV_INCLUDE ${OpenCV_INCLUDE_DIRS})
else()
  find_path(GS_OPENCV_INCLUDE opencv2/core.hpp PATH_SUFFIXES opencv4)
  foreach(m ${GS_VISION_MODULES})
    find_library(GS_OPENCV_${m} opencv_${m})
    if(NOT GS_OPENCV_${m})
      set(GS_OPENCV_INCLUDE GS_OPENCV_INCLUDE-NOTFOUND)
    endif()
  endforeach()
  set(GS_OPENCV_LIBS ${GS_OPENCV_core} ${GS_OPENCV_imgproc} ${GS_OPENCV_calib3d})
  set(GS_OPENCV_CAPTURE_LIBS ${GS_OPENCV_core} ${GS_OPENCV_imgcodecs} ${GS_OPENCV_videoio})
endif()
find_package(lemon CONFIG QUIET)

if(GS_OPENCV_INCLUDE AND lemon_FOUND)
  set(GS_HAVE_VISION ON PARENT_SCOPE)
  # videoio and imgcodecs (244 shared libraries in Debian 12) are loaded on demand, through the
  # capture module (capture/capture_module.h), so that the other commands start fast.
  add_library(gs_vision_capture MODULE capture/capture_module.cpp)
  target_include_directories(gs_vision_capture PRIVATE ${GS_SOURCE_DIR})
  target_include_directories(gs_vision_capture SYSTEM PRIVATE ${GS_OPENCV_INCLUDE})
  target_link_libraries(gs_vision_capture PRIVATE ${GS_OPENCV_CAPTURE_LIBS})
  set_target_properties(gs_vision_capture PROPERTIES PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
  install(TARGETS gs_vision_capture LIBRARY DESTINATION lib/globalswarm)

  add_library(gs_vision STATIC
    capture/capture.cpp
    table_camera.cpp
    robot_detector.cpp
    object_locator.cpp
    camera_tracker.cpp
    video_source.cpp
    track_setup.cpp
    camera_calibration.cpp
    camera_input.cpp
  )
  target_include_directories(gs_vision SYSTEM PUBLIC ${GS_OPENCV_INCLUDE})
  # LEMON 1.3.1's maps call std::allocator<T>::construct/destroy, which C++20 removed: the one
  # file that includes LEMON is compiled as C++17 (the same libstdc++ ABI).
  add_library(gs_vision_assignment OBJECT robot_tracker.cpp)
  set_target_properties(gs_vision_assignment PROPERTIES CXX_STANDARD 17 POSITION_INDEPENDENT_CODE ON)
  target_include_directories(gs_vision_assignment PRIVATE ${GS_SOURCE_DIR})
  target_include_directories(gs_vision_assignment SYSTEM PRIVATE ${GS_OPENCV_INCLUDE} ${LEMON_INCLUDE_DIRS})
  target_compile_options(gs_vision_assignment PRIVATE -Wno-deprecated-declarations)
  target_sources(gs_vision PRIVATE $<TARGET_OBJECTS:gs_vision_assignment>)
  target_link_libraries(gs_vision PUBLIC gs_core gs_hardware ${GS_OPENCV_LIBS} ${LEMON_LIBRARIES} ${CMAKE_DL_LIBS})
  target_compile_definitions(gs_vision PRIVATE GS_CAPTURE_MODULE_PATH="$<TARGET_FILE:gs_vision_capture>")
  add_dependencies(gs_vision gs_vision_capture)

  # `globalswarm track` and `globalswarm camera-calibrate`
  add_library(gs_vision_cli OBJECT cli/track_command.cpp cli/camera_calibrate_command.cpp
                                   cli/camera_input_register.cpp)
  target_link_libraries(gs_vision_cli PRIVATE gs_vision gs_core)
  target_link_libraries(gs_vision_cli INTERFACE gs_vision)

  # Synthetic footage with known truth (core run -> render camera view -> ffmpeg), for tests and
  # the benchmark.
  add_library(gs_vision_testing STATIC testing/footage.cpp)
  target_link_libraries(gs_vision_testing PUBLIC gs_vision gs_render)

  # Every vision test's main() is testing/vision_test_main.cpp: the capability "opencv" (and
  # "ffmpeg" for the tests that encode footage), skipped or failed under GS_REQUIRE_ALL=1.
  gs_add_test(vision_test
    SOURCES table_camera_test.cpp robot_tracker_test.cpp testing/vision_test_main.cpp
    LIBS gs_vision gs_render gs_capability
    LABELS vision)
  # Renders 10 s of 1080p footage (about a minute on two cores).
  gs_add_test(vision_accuracy_test
    SOURCES tracking_accuracy_test.cpp testing/vision_test_main.cpp
    LIBS gs_vision_testing gs_capability
    LABELS vision
    DEFINITIONS GS_VISION_TEST_NEEDS_FFMPEG)

  # `track` and `camera-calibrate` as processes: the round trip render -> track -> fit, bad input,
  # the calibration on rendered chessboards; the live loop virtual-rig --camera-url -> validate
  # --tracker camera:URL.
  gs_add_test(vision_cli_test
    SOURCES cli/track_command_test.cpp cli/camera_loop_test.cpp ../cli/test_process.cpp testing/vision_test_main.cpp
    LIBS gs_vision gs_render gs_core gs_capability
    LABELS vision
    DEFINITIONS GS_BINARY="$<TARGET_FILE:globalswarm>" GS_VISION_TEST_NEEDS_FFMPEG
    DEPENDS globalswarm)

  set_property(GLOBAL APPEND PROPERTY GS_BENCH_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/vision_bench.cpp)
  set_property(GLOBAL APPEND PROPERTY GS_BENCH_LIBS gs_vision_testing)

else()
  message(STATUS "hardware/vision: OpenCV (libopencv-{core,imgproc,imgcodecs,videoio,calib3d}-dev) or LEMON "
                 "(liblemon-dev) not found: `track` and `camera-calibrate` are not built")
  gs_add_missing_capability_test(vision_opencv opencv
    "OpenCV 4 (libopencv-core-dev libopencv-imgproc-dev libopencv-imgcodecs-dev libopencv-videoio-dev libopencv-calib3d-dev) or LEMON (liblemon-dev) was not found at configure time"
    LABELS "cpu;vision")
  set(GS_HAVE_VISION OFF PARENT_SCOPE)
endif()
