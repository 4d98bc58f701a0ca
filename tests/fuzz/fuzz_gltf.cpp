// libFuzzer: glTF 2.0 through load_scene (tinygltf, then the node hierarchy, materials, cameras
// and the same checks as OBJ). Input: a binary .glb when it starts with the magic "glTF", else
// .gltf JSON, a NUL, then the bytes of buffer.bin (the seeds' buffers use that uri). A SceneError
// is the loader's answer to bad input; anything else is a finding.
#include <cstdint>
#include <cstring>

#include "fuzz_scene_files.h"
#include "scene/load_scene.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace radbake;
  std::filesystem::path path;
  if (size >= 4 && std::memcmp(data, "glTF", 4) == 0) {
    path = fuzz::scratch_dir() / "scene.glb";
    fuzz::write_file(path, data, size);
  } else {
    path = fuzz::write_split("scene.gltf", "buffer.bin", data, size);
  }
  try {
    scene::load_scene(path);
  } catch (const scene::SceneError&) {
  }
  return 0;
}
