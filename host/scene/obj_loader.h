// Wavefront OBJ + MTL through tinyobjloader (double precision), checked line by line by
// scene/obj_scan.h. Kd is the reflectance (times map_Kd's texels: scene/material_texture.h), Ke the
// emission. Internal to radbake_scene.
#pragma once

#include <filesystem>

#include "scene/raw_scene.h"

namespace radbake::scene {

RawScene load_obj(const std::filesystem::path& path, Diagnostics& out);

}  // namespace radbake::scene
