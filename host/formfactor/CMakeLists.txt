# Form factors: the methods, each its own library, and what joins them to the mesher.
find_package(glm CONFIG REQUIRED)
add_subdirectory(exact)

# Rows of a matrix over threads, for every method that fills one row by row.
find_package(Threads REQUIRED)
add_library(radbake_ff_rows STATIC row_scheduler.cpp)
target_include_directories(radbake_ff_rows PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(radbake_ff_rows PRIVATE Threads::Threads)
radbake_warnings(radbake_ff_rows)

add_subdirectory(hemicube)
add_subdirectory(raycast)
add_subdirectory(high)

add_library(radbake_formfactor STATIC from_mesh.cpp exact_matrix.cpp matrix_stats.cpp cache.cpp method.cpp cull.cpp)
add_library(radbake::formfactor ALIAS radbake_formfactor)
target_include_directories(radbake_formfactor PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(radbake_formfactor PUBLIC radbake_scene radbake_ff_exact radbake_ff_hemicube radbake_ff_raycast radbake_ff_high radbake_host glm::glm
                      PRIVATE radbake_ff_rows)
radbake_warnings(radbake_formfactor)

# Tests of culling: tests/formfactor/cull/ (the methods' own tests are built beside each method).
if(NOT DEFINED RADBAKE_BUILD_TESTS OR RADBAKE_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  cmake_path(ABSOLUTE_PATH CMAKE_CURRENT_SOURCE_DIR NORMALIZE OUTPUT_VARIABLE _ff_dir)
  cmake_path(APPEND _ff_dir ../../tests/formfactor OUTPUT_VARIABLE _ff_tests_dir)
  cmake_path(NORMAL_PATH _ff_tests_dir)
  file(GLOB _ff_cull_test_sources CONFIGURE_DEPENDS ${_ff_tests_dir}/cull/*.cpp)
  add_executable(radbake_ff_cull_tests ${_ff_cull_test_sources})
  target_link_libraries(radbake_ff_cull_tests PRIVATE radbake_formfactor GTest::gtest_main)
  target_include_directories(radbake_ff_cull_tests PRIVATE ${_ff_tests_dir}/cull ${_ff_tests_dir}/hemicube)
  radbake_warnings(radbake_ff_cull_tests)
  gtest_discover_tests(radbake_ff_cull_tests DISCOVERY_TIMEOUT 60)
endif()
