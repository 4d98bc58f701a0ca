// libFuzzer: glTF 2.0 through load_scene, from memory (tinygltf, then the node hierarchy,
// materials, cameras and the same checks as OBJ). Input: a binary .glb when it starts with the
// magic "glTF", else .gltf JSON, a NUL, then the bytes of buffer.bin (the seeds' buffers use that
// uri). A SceneError is the loader's answer to bad input; anything else is a finding.
#include <cstdint>
#include <cstring>
#include <string>

#include "fuzz_scene_files.h"
#include "scene/load_scene.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace radbake;
  const scene::InMemoryScene file = size >= 4 && std::memcmp(data, "glTF", 4) == 0
                                        ? scene::InMemoryScene{"scene.glb",
                                                               std::string(reinterpret_cast<const char*>(data), size),
                                                               {}}
                                        : fuzz::split("scene.gltf", "buffer.bin", data, size);
  try {
    scene::load_scene(file);
  } catch (const scene::SceneError&) {
  }
  return 0;
}
