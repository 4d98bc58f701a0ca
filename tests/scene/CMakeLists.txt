# One object per file (no unity build, CMakeLists.txt): files here still define local helpers of the
# same name (box(), refusal()); when one shared helper serves them, drop this line.
set(CMAKE_UNITY_BUILD OFF)
# Loading and meshing: the real files under ../shared/scenes read in place, bad files refused by
# name and line, the mesher's invariants.
# The scene tests' helpers (where the scenes are, temporary folders, mesh checks) serve the tests of
# the folders that read scenes too.
# texture_files writes its PNGs with stb_image_write (libstb-dev, as host/scene reads them);
# lightmap_uv_scenes writes glTF files with TinyGLTF.
find_package(TinyGLTF REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(RADBAKE_TEST_STB REQUIRED IMPORTED_TARGET stb)
add_library(radbake_scene_test_support STATIC temp_dir.cpp mesh_checks.cpp lightmap_uv_scenes.cpp texture_files.cpp)
target_include_directories(radbake_scene_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(radbake_scene_test_support PUBLIC radbake_scene GTest::gtest PRIVATE TinyGLTF::TinyGLTF PkgConfig::RADBAKE_TEST_STB)
target_compile_definitions(radbake_scene_test_support PUBLIC RADBAKE_PROJECT_SCENES="${PROJECT_SOURCE_DIR}/scenes"
                           RADBAKE_SHARED_SCENES="${RADBAKE_SHARED_SCENES}")
radbake_warnings(radbake_scene_test_support)

radbake_test_binary(scene
  SOURCES polygon_test.cpp units_test.cpp cornell_original_test.cpp cornell_box_test.cpp project_cornell_test.cpp
          bad_files_test.cpp obj_policies_test.cpp gltf_test.cpp quad_grid_test.cpp triangle_refine_test.cpp mesher_test.cpp
          contact_lines_test.cpp
          fuzzed_files_test.cpp lightmap_uvs_test.cpp texture_test.cpp in_memory_test.cpp elements_test.cpp
  LINKS radbake_scene radbake_scene_test_support TinyGLTF::TinyGLTF)
