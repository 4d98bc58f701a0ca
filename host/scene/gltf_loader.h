// glTF 2.0 (.gltf with its buffers, or .glb) through tinygltf. baseColorFactor is the
// reflectance (times baseColorTexture, decoded by stb_image: scene/material_texture.h), emissiveFactor ×
// KHR_materials_emissive_strength the emission; the default scene's node hierarchy places the meshes; the first camera node met
// becomes the camera. Metres, by the specification. Internal to radbake_scene.
#pragma once

#include <string>

#include "scene/raw_scene.h"
#include "scene/side_files.h"

namespace radbake::scene {

// `file` names the glTF in messages, `bytes` is its content (a .glb when it starts with "glTF");
// the buffers and images its uris name come from `side`.
RawScene load_gltf(const std::string& file, const std::string& bytes, const SideFiles& side, Diagnostics& out);

}  // namespace radbake::scene
