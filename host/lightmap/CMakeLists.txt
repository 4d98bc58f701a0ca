# Lightmaps: an atlas of per-surface charts for a patch mesh, and the bake of a solve into it.
find_package(glm CONFIG REQUIRED)

add_library(radbake_lightmap STATIC
  chart_frame.cpp
  shelf_packer.cpp
  nearest_texel.cpp
  patch_interpolation.cpp
  atlas.cpp
  bake.cpp
)
add_library(radbake::lightmap ALIAS radbake_lightmap)
# Users include "lightmap/...", as the rest of host/ is included.
target_include_directories(radbake_lightmap PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(radbake_lightmap PUBLIC radbake_scene radbake_image glm::glm)
radbake_warnings(radbake_lightmap)

if(NOT DEFINED RADBAKE_BUILD_TESTS OR RADBAKE_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  set(lightmap_tests ${CMAKE_CURRENT_SOURCE_DIR}/../../tests/lightmap)
  set(scene_tests ${CMAKE_CURRENT_SOURCE_DIR}/../../tests/scene)
  add_executable(radbake_lightmap_tests
    ${lightmap_tests}/shelf_packer_test.cpp
    ${lightmap_tests}/nearest_texel_test.cpp
    ${lightmap_tests}/patch_interpolation_test.cpp
    ${lightmap_tests}/atlas_test.cpp
    ${lightmap_tests}/bake_test.cpp
    ${lightmap_tests}/cornell_atlas_test.cpp
    ${lightmap_tests}/atlas_checks.cpp
    ${lightmap_tests}/small_meshes.cpp
    ${scene_tests}/temp_dir.cpp
  )
  target_include_directories(radbake_lightmap_tests PRIVATE ${lightmap_tests} ${scene_tests})
  target_link_libraries(radbake_lightmap_tests PRIVATE radbake_lightmap radbake_scene radbake_image GTest::gtest_main)
  target_compile_definitions(radbake_lightmap_tests PRIVATE
    RADBAKE_SHARED_SCENES="${RADBAKE_SHARED_SCENES}"
    RADBAKE_PROJECT_SCENES="${CMAKE_CURRENT_SOURCE_DIR}/../../scenes")
  radbake_warnings(radbake_lightmap_tests)
  gtest_discover_tests(radbake_lightmap_tests DISCOVERY_TIMEOUT 60)
endif()
