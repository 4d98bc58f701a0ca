# The baked scene as binary glTF (tinygltf: libtinygltf-dev, the writer the scene loader's reader
# comes with). Users include "export/...".
find_package(glm CONFIG REQUIRED)
find_package(TinyGLTF REQUIRED)

add_library(radbake_export STATIC scene_glb.cpp)
add_library(radbake::export ALIAS radbake_export)
radbake_host_include_root(radbake_export export)
target_link_libraries(radbake_export PUBLIC radbake_scene radbake_image glm::glm PRIVATE radbake_render TinyGLTF::TinyGLTF radbake_io)
radbake_warnings(radbake_export)
