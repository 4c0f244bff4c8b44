# render: off-screen frames (OSMesa / EGL), videos, contact sheets.
# render/image/ is the PNG and image-comparison library (its own CMakeLists.txt).
add_subdirectory(image)
