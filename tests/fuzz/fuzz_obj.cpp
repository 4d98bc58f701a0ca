// libFuzzer: Wavefront OBJ and its MTL through load_scene, the entry point `radbake bake` and
// `radbake scene` read users' files with (tinyobjloader, the line scanner, welding, planarity,
// coplanar pairs, the material policy). Input: OBJ text, a NUL, then the text of scene.mtl (the
// seeds say `mtllib scene.mtl`). A SceneError is the loader's answer to bad input; anything else
// (a crash, a sanitizer report, another exception) is a finding.
#include <cstdint>

#include "fuzz_scene_files.h"
#include "scene/load_scene.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = radbake::fuzz::write_split("scene.obj", "scene.mtl", data, size);
  try {
    radbake::scene::load_scene(path);
  } catch (const radbake::scene::SceneError&) {
  }
  return 0;
}
