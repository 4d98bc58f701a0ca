// A material's albedo texture, decoded once per scene: both loaders hand what the file names here,
// and a texture that is missing or cannot be decoded becomes a warning naming the file (and line),
// the material, the texture path and the fallback (Kd, or the base colour factor), never a refusal:
// the bake goes on with the factor alone. Internal to radbake_scene.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "scene/raw_scene.h"

namespace radbake::scene {

struct TextureSource {
  std::string material;  // its name, for the warning
  std::string file;      // where the material is defined (the MTL file, the glTF file)
  int line = 0;          // its `newmtl` line; 0 for glTF
  std::string named;     // the texture as the file names it (map_Kd's path, the image's URI or "images[N]")
  std::string path;      // the file to read; empty when the bytes are embedded (or there is no file)
  const std::vector<std::uint8_t>* bytes = nullptr;  // embedded (glTF data URI or buffer view); else the file is read
  std::string missing;                               // why there is nothing to read, when neither a file nor bytes are there
  std::string fallback;                              // what the reflectance is without it: "Kd (0.8, 0.8, 0.8)"
  Wrap wrap_u = Wrap::repeat, wrap_v = Wrap::repeat;
};

// Index into raw.textures (one decode per path and wrap modes), or -1 after the warning. A texture
// read from a file is also one of raw.inputs.
int load_material_texture(RawScene& raw, const TextureSource& source, Diagnostics& out);

}  // namespace radbake::scene
