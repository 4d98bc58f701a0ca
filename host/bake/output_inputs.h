// An output folder inside the scene's own folder tree is fine (`--out room/bake` beside
// `room/room.obj`); one whose replacement would remove an input is not. The bake replaces DIR as a
// whole (io/staged_directory.h), so every file under DIR goes: the check is whether any file the
// scene was read from (the scene file, its MTL libraries, its textures, a glTF's .bin buffers and
// images: scene::Scene::inputs) is DIR itself or lies under it. Run before any stage that writes
// or computes.
#pragma once

#include <filesystem>

#include "scene/scene.h"

namespace radbake::bake {

// Throws std::invalid_argument "--out DIR would replace the folder D as a whole, deleting FILE
// (ROLE), an input of this bake: ..." for the first input under `out`. Inputs that do not exist (a missing
// texture) cannot be overwritten and do not count.
void check_output_keeps_inputs(const std::filesystem::path& out, const scene::Scene& scene);

}  // namespace radbake::bake
