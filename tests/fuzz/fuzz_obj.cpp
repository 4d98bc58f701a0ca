// libFuzzer: Wavefront OBJ and its MTL through load_scene, the entry point `radbake bake` and
// `radbake scene` read users' files with (tinyobjloader, the line scanner, welding, planarity,
// coplanar pairs, the material policy), from memory: the path's loader without the disk. Input:
// OBJ text, a NUL, then the text of scene.mtl (the seeds say `mtllib scene.mtl`). A SceneError is
// the loader's answer to bad input; anything else (a crash, a sanitizer report, another
// exception) is a finding.
#include <cstdint>

#include "fuzz_scene_files.h"
#include "scene/load_scene.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    radbake::scene::load_scene(radbake::fuzz::split("scene.obj", "scene.mtl", data, size));
  } catch (const radbake::scene::SceneError&) {
  }
  return 0;
}
