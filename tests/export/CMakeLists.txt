# One object per file (no unity build, CMakeLists.txt): joined, GCC 12 under the asan preset's -O1
# and sanitizers warns of a memset of 2^64 - 101 bytes in std::fill (-Wstringop-overflow, a false
# positive of its inlining; each file alone compiles clean).
set(CMAKE_UNITY_BUILD OFF)
# The baked scene as binary glTF, read back by tinygltf and checked by the Khronos validator, which
# runs from tools/gltf-validator (scripts/setup installs it).
find_package(TinyGLTF REQUIRED)
find_program(RADBAKE_NODE node)
if(NOT RADBAKE_NODE)
  radbake_test_tool_missing("node (Debian: nodejs npm), for the Khronos glTF validator test")
  set(RADBAKE_NODE "")
endif()
radbake_test_binary(export SOURCES scene_glb_test.cpp gltf_validator_test.cpp cornell_bake.cpp
                    LINKS radbake_export radbake_display radbake_image radbake_scene_test_support TinyGLTF::TinyGLTF)
target_compile_definitions(radbake_export_tests PRIVATE RADBAKE_NODE="${RADBAKE_NODE}"
                           RADBAKE_GLTF_VALIDATOR="${PROJECT_SOURCE_DIR}/tools/gltf-validator")
