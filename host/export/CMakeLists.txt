# The baked scene as binary glTF (tinygltf: libtinygltf-dev, the writer the scene loader's reader
# comes with). Users include "export/...".
find_package(glm CONFIG REQUIRED)
find_package(TinyGLTF REQUIRED)

add_library(radbake_export STATIC scene_glb.cpp)
add_library(radbake::export ALIAS radbake_export)
target_include_directories(radbake_export PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
# radbake_host for write_file_atomically (host/io), as radbake_image does.
target_link_libraries(radbake_export PUBLIC radbake_scene radbake_image glm::glm PRIVATE radbake_render TinyGLTF::TinyGLTF radbake_host)
radbake_warnings(radbake_export)

# Tests: tests/export/. The Khronos validator runs from tools/gltf-validator (scripts/setup installs
# it); without node the validation test is skipped and says why
# (cmake/RadbakeTestTools.cmake: scripts/test refuses that).
if(NOT DEFINED RADBAKE_BUILD_TESTS OR RADBAKE_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  find_program(RADBAKE_NODE node)
  if(NOT RADBAKE_NODE)
    radbake_test_tool_missing("node (Debian: nodejs npm), for the Khronos glTF validator test")
    set(RADBAKE_NODE "")
  endif()
  set(export_tests ${CMAKE_CURRENT_SOURCE_DIR}/../../tests/export)
  # Temporary folders come from the scene tests' helper (tests/scene/temp_dir.cpp).
  set(scene_tests ${CMAKE_CURRENT_SOURCE_DIR}/../../tests/scene)
  add_executable(radbake_export_tests
    ${export_tests}/scene_glb_test.cpp
    ${export_tests}/gltf_validator_test.cpp
    ${export_tests}/cornell_bake.cpp
    ${scene_tests}/temp_dir.cpp
  )
  target_include_directories(radbake_export_tests PRIVATE ${export_tests} ${scene_tests} ${CMAKE_CURRENT_SOURCE_DIR}/../../tests)
  target_link_libraries(radbake_export_tests PRIVATE radbake_export radbake_display radbake_image TinyGLTF::TinyGLTF GTest::gtest_main)
  target_compile_definitions(radbake_export_tests PRIVATE
    RADBAKE_NODE="${RADBAKE_NODE}"
    RADBAKE_GLTF_VALIDATOR="${CMAKE_CURRENT_SOURCE_DIR}/../../tools/gltf-validator"
    RADBAKE_SHARED_SCENES="${RADBAKE_SHARED_SCENES}"
    RADBAKE_PROJECT_SCENES="${CMAKE_CURRENT_SOURCE_DIR}/../../scenes")
  radbake_warnings(radbake_export_tests)
  gtest_discover_tests(radbake_export_tests DISCOVERY_TIMEOUT 60)
endif()
