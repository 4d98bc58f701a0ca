// Wavefront OBJ + MTL through tinyobjloader (double precision), checked line by line by
// scene/obj_scan.h. Kd is the reflectance (times map_Kd's texels: scene/material_texture.h), Ke the
// emission. Internal to radbake_scene.
#pragma once

#include <string>

#include "scene/raw_scene.h"
#include "scene/side_files.h"

namespace radbake::scene {

// `file` names the OBJ in messages, `text` is its content; its material libraries come from `side`.
RawScene load_obj(const std::string& file, const std::string& text, const SideFiles& side, Diagnostics& out);

}  // namespace radbake::scene
