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
# Users include "image/...", as the rest of host/ is included.
target_include_directories(radbake_image PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
# radbake_host for write_file_atomically (host/io), as radbake_formfactor does.
target_link_libraries(radbake_image PUBLIC glm::glm PRIVATE PNG::PNG OpenEXR::OpenEXR radbake_host)
radbake_warnings(radbake_image)

if(NOT DEFINED RADBAKE_BUILD_TESTS OR RADBAKE_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # The independent second readers: libpng's and OpenEXR's own command-line checkers.
  find_program(RADBAKE_PNGCHECK pngcheck REQUIRED)
  find_program(RADBAKE_EXRHEADER exrheader REQUIRED)
  # Temporary folders come from the scene tests' helper (tests/scene/temp_dir.cpp).
  set(scene_tests ${CMAKE_CURRENT_SOURCE_DIR}/../../tests/scene)
  add_executable(radbake_image_tests
    tone_map_test.cpp
    auto_exposure_test.cpp
    png_file_test.cpp
    exr_file_test.cpp
    second_reader_test.cpp
    ${scene_tests}/temp_dir.cpp
  )
  target_include_directories(radbake_image_tests PRIVATE ${scene_tests})
  target_link_libraries(radbake_image_tests PRIVATE radbake_image radbake_scene GTest::gtest_main)
  target_compile_definitions(radbake_image_tests PRIVATE
    RADBAKE_PNGCHECK="${RADBAKE_PNGCHECK}"
    RADBAKE_EXRHEADER="${RADBAKE_EXRHEADER}"
    RADBAKE_SHARED_SCENES="${RADBAKE_SHARED_SCENES}"
    RADBAKE_PROJECT_SCENES="${CMAKE_CURRENT_SOURCE_DIR}/../../scenes")
  radbake_warnings(radbake_image_tests)
  gtest_discover_tests(radbake_image_tests DISCOVERY_TIMEOUT 60)
endif()
