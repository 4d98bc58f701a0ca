# Scenes and meshing: OBJ/MTL (tinyobjloader) and glTF 2.0 (tinygltf) into a Scene, then patches.
# Debian 12 ships CMake config files for all three dependencies.
find_package(glm REQUIRED)             # glm::glm (libglm-dev)
find_package(tinyobjloader REQUIRED)   # tinyobjloader::tinyobjloader_double (libtinyobjloader-dev)
find_package(TinyGLTF REQUIRED)        # TinyGLTF::TinyGLTF (libtinygltf-dev; images decoded by libstb0)

add_library(radbake_scene STATIC
  diagnostic.cpp
  scene.cpp
  units.cpp
  polygon.cpp
  weld.cpp
  planar_faces.cpp
  coplanar_pairs.cpp
  overlap.cpp
  surface_grouping.cpp
  material_policy.cpp
  build_scene.cpp
  obj_scan.cpp
  obj_loader.cpp
  gltf_loader.cpp
  load_scene.cpp
  quad_grid.cpp
  triangle_refine.cpp
  surface_quads.cpp
  mesher.cpp
)
add_library(radbake::scene ALIAS radbake_scene)
# Users include "scene/...", as the rest of host/ is included.
target_include_directories(radbake_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
# Double precision coordinates: the measured Cornell box has 0.1 mm detail on a 559 mm box.
target_link_libraries(radbake_scene PUBLIC glm::glm PRIVATE tinyobjloader::tinyobjloader_double TinyGLTF::TinyGLTF)
radbake_warnings(radbake_scene)

# The real files under ../shared/scenes are read in place, never copied into the project.
set(RADBAKE_SHARED_SCENES "${CMAKE_SOURCE_DIR}/../shared/scenes" CACHE PATH
    "Scenes written elsewhere (shared/scenes beside the project), read in place by the scene tests")

if(NOT DEFINED RADBAKE_BUILD_TESTS OR RADBAKE_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  set(scene_tests ${CMAKE_CURRENT_SOURCE_DIR}/../../tests/scene)
  add_executable(radbake_scene_tests
    ${scene_tests}/polygon_test.cpp
    ${scene_tests}/units_test.cpp
    ${scene_tests}/cornell_original_test.cpp
    ${scene_tests}/cornell_box_test.cpp
    ${scene_tests}/project_cornell_test.cpp
    ${scene_tests}/bad_files_test.cpp
    ${scene_tests}/fuzzed_files_test.cpp
    ${scene_tests}/obj_policies_test.cpp
    ${scene_tests}/gltf_test.cpp
    ${scene_tests}/quad_grid_test.cpp
    ${scene_tests}/triangle_refine_test.cpp
    ${scene_tests}/mesher_test.cpp
    ${scene_tests}/mesh_checks.cpp
    ${scene_tests}/temp_dir.cpp
  )
  target_include_directories(radbake_scene_tests PRIVATE ${scene_tests})
  target_link_libraries(radbake_scene_tests PRIVATE radbake_scene TinyGLTF::TinyGLTF GTest::gtest_main)
  target_compile_definitions(radbake_scene_tests PRIVATE
    RADBAKE_SHARED_SCENES="${RADBAKE_SHARED_SCENES}"
    RADBAKE_PROJECT_SCENES="${CMAKE_CURRENT_SOURCE_DIR}/../../scenes")
  radbake_warnings(radbake_scene_tests)
  gtest_discover_tests(radbake_scene_tests DISCOVERY_TIMEOUT 60)
endif()
