# render/image: PNG I/O, pixel hashing, the image comparator and the golden-image machinery.
find_package(PNG REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)

add_library(gs_image STATIC
  png.cpp
  pixel_hash.cpp
)
target_link_libraries(gs_image PUBLIC gs_core PRIVATE PNG::PNG OpenSSL::Crypto)

gs_add_test(image_png_test
  SOURCES png_test.cpp
  LIBS gs_image PNG::PNG)
