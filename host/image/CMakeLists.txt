# Images: a linear RGB image and its two files, an 8-bit sRGB PNG (libpng) and a linear half-float
# OpenEXR (OpenEXR 3). Debian 12: libpng-dev (FindPNG), libopenexr-dev (CMake config, 3.1).
find_package(PNG REQUIRED)
find_package(OpenEXR 3 CONFIG REQUIRED)
find_package(glm CONFIG REQUIRED)

add_library(radbake_image STATIC
  image_shape.cpp
  tone_map.cpp
  auto_exposure.cpp
  png_file.cpp
  exr_file.cpp
)
add_library(radbake::image ALIAS radbake_image)
radbake_host_include_root(radbake_image image)
target_link_libraries(radbake_image PUBLIC glm::glm PRIVATE PNG::PNG OpenEXR::OpenEXR radbake_io)
radbake_warnings(radbake_image)
