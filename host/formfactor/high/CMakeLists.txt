# The accurate (`high`) method: exact unoccluded factors from formfactor/exact, times a visibility
# from formfactor/raycast's Embree rays only where a conservative blocker test says something may
# stand between the pair. Users include "formfactor/high/high.h".
find_package(glm CONFIG REQUIRED)
find_package(embree 3 CONFIG REQUIRED)

add_library(radbake_ff_high STATIC high.cpp blocker_index.cpp)
add_library(radbake::ff_high ALIAS radbake_ff_high)
# host/, so that users write #include "formfactor/high/...".
target_include_directories(radbake_ff_high PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../..)
# The exact kernel's quadrature is in the public options; the ray caster's internals and Embree are not.
target_link_libraries(radbake_ff_high PUBLIC radbake_ff_exact glm::glm PRIVATE radbake_ff_raycast radbake_ff_rows embree)
target_compile_features(radbake_ff_high PUBLIC cxx_std_20)
radbake_warnings(radbake_ff_high)

# Tests: tests/formfactor/high/, with the scene builders of tests/formfactor/hemicube/ and the
# shadowed-squares oracle of tests/formfactor/raycast/.
if(NOT DEFINED RADBAKE_BUILD_TESTS OR RADBAKE_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  cmake_path(ABSOLUTE_PATH CMAKE_CURRENT_SOURCE_DIR NORMALIZE OUTPUT_VARIABLE _ff_high_dir)
  cmake_path(APPEND _ff_high_dir ../../../tests/formfactor OUTPUT_VARIABLE _ff_tests_dir)
  cmake_path(NORMAL_PATH _ff_tests_dir)
  file(GLOB _ff_high_test_sources CONFIGURE_DEPENDS ${_ff_tests_dir}/high/*.cpp)
  add_executable(radbake_ff_high_tests ${_ff_high_test_sources})
  target_link_libraries(radbake_ff_high_tests PRIVATE radbake_ff_high radbake_ff_exact radbake_formfactor GTest::gtest_main)
  target_include_directories(radbake_ff_high_tests PRIVATE ${_ff_tests_dir}/high ${_ff_tests_dir}/hemicube ${_ff_tests_dir}/raycast)
  target_compile_definitions(radbake_ff_high_tests PRIVATE
    RADBAKE_PROJECT_SCENES="${PROJECT_SOURCE_DIR}/scenes" RADBAKE_SHARED_SCENES="${RADBAKE_SHARED_SCENES}")
  radbake_warnings(radbake_ff_high_tests)
  gtest_discover_tests(radbake_ff_high_tests DISCOVERY_TIMEOUT 60)
endif()
