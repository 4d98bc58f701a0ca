// glTF 2.0 (.gltf with its buffers, or .glb) through tinygltf. baseColorFactor is the
// reflectance (times baseColorTexture, decoded by stb_image: scene/material_texture.h), emissiveFactor ×
// KHR_materials_emissive_strength the emission; the default scene's node hierarchy places the meshes; the first camera node met
// becomes the camera. Metres, by the specification. Internal to radbake_scene.
#pragma once

#include <filesystem>

#include "scene/raw_scene.h"

namespace radbake::scene {

RawScene load_gltf(const std::filesystem::path& path, Diagnostics& out);

}  // namespace radbake::scene
