# The rendered view: a software rasteriser, the camera it looks through and the checks on where
# that camera stands. Users include "render/...". LinearImage (image/image.h) is header-only here.
find_package(glm CONFIG REQUIRED)

add_library(radbake_render STATIC
  view_camera.cpp
  view_triangles.cpp
  camera_placement.cpp
  choose_camera.cpp
  rasteriser.cpp
)
add_library(radbake::render ALIAS radbake_render)
target_include_directories(radbake_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(radbake_render PUBLIC radbake_scene glm::glm)
radbake_warnings(radbake_render)

# Tests: tests/render/.
if(NOT DEFINED RADBAKE_BUILD_TESTS OR RADBAKE_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  set(render_tests ${CMAKE_CURRENT_SOURCE_DIR}/../../tests/render)
  add_executable(radbake_render_tests
    ${render_tests}/view_camera_test.cpp
    ${render_tests}/rasteriser_test.cpp
    ${render_tests}/choose_camera_test.cpp
  )
  target_include_directories(radbake_render_tests PRIVATE ${render_tests})
  target_link_libraries(radbake_render_tests PRIVATE radbake_render radbake_display GTest::gtest_main)
  target_compile_definitions(radbake_render_tests PRIVATE RADBAKE_PROJECT_SCENES="${CMAKE_CURRENT_SOURCE_DIR}/../../scenes")
  radbake_warnings(radbake_render_tests)
  gtest_discover_tests(radbake_render_tests DISCOVERY_TIMEOUT 60)
endif()
