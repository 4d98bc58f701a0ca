# Display: patch radiosity carried to the mesh's vertices. Users include "display/...".
find_package(glm CONFIG REQUIRED)

add_library(radbake_display STATIC vertex_radiosity.cpp)
add_library(radbake::display ALIAS radbake_display)
target_include_directories(radbake_display PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(radbake_display PUBLIC radbake_scene glm::glm)
radbake_warnings(radbake_display)

# Tests: tests/display/.
if(NOT DEFINED RADBAKE_BUILD_TESTS OR RADBAKE_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  set(display_tests ${CMAKE_CURRENT_SOURCE_DIR}/../../tests/display)
  add_executable(radbake_display_tests ${display_tests}/vertex_radiosity_test.cpp)
  target_include_directories(radbake_display_tests PRIVATE ${display_tests})
  target_link_libraries(radbake_display_tests PRIVATE radbake_display GTest::gtest_main)
  radbake_warnings(radbake_display_tests)
  target_compile_definitions(radbake_display_tests PRIVATE RADBAKE_PROJECT_SCENES="${CMAKE_CURRENT_SOURCE_DIR}/../../scenes")
  gtest_discover_tests(radbake_display_tests DISCOVERY_TIMEOUT 60)
endif()
