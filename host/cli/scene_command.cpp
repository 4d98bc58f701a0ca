// `radbake scene SCENE`: loads and meshes a scene and says what it found and what it did about
// it: every fix, drop and warning with file and line, then surfaces, patches, occluders and the
// channels the solve will use. A file that cannot be loaded fails with its file:line: reason.
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "bake/scene_stage.h"
#include "commands.h"
#include "scene/mesher.h"

namespace radbake::cli {
namespace {

struct SceneOptions {
  std::string path;
  double patch_size = 0;
  std::string units;
  bool json = false;
};

int run_scene(const SceneOptions& o) {
  // The bake's load stage; the mesher itself, not the mesh stage, since this command also describes
  // a scene the bake refuses (one with nothing that reflects or emits).
  const bake::LoadedScene loaded = bake::run_load_stage(o.path, o.units);
  const scene::PatchMesh mesh = scene::mesh_scene(loaded.scene, {o.patch_size});
  if (o.json) {
    const nlohmann::json diagnostics = loaded.warnings;
    const nlohmann::json out{{"file", o.path},
                             {"metres_per_unit", loaded.scene.metres_per_unit},
                             {"materials", loaded.scene.materials.size()},
                             {"surfaces", loaded.scene.surfaces.size()},
                             {"occluder_surfaces", mesh.occluder_surfaces.size()},
                             {"patch_size", mesh.patch_size},
                             {"patches", mesh.patches.size()},
                             {"channels", mesh.channel_count()},
                             {"diagnostics", diagnostics}};
    std::printf("%s\n", out.dump(2).c_str());
    return 0;
  }
  for (const std::string& w : loaded.warnings) std::fprintf(stderr, "%s\n", w.c_str());
  std::printf("%s: %zu surfaces (%zu only occlude), %zu materials, %g m per unit\n", o.path.c_str(), loaded.scene.surfaces.size(),
              mesh.occluder_surfaces.size(), loaded.scene.materials.size(), loaded.scene.metres_per_unit);
  std::printf("patch size %g: %zu patches, %d channel%s\n", mesh.patch_size, mesh.patches.size(), mesh.channel_count(),
              mesh.channel_count() == 1 ? " (grey scene)" : "s");
  return 0;
}

}  // namespace

void add_scene_command(CLI::App& app) {
  auto options = std::make_shared<SceneOptions>();
  CLI::App* cmd = app.add_subcommand("scene", "Load and mesh a scene (OBJ+MTL, glTF, glb) and report what was found");
  cmd->add_option("SCENE", options->path, "Scene file")->required();
  cmd->add_option("--patch-size", options->patch_size, "Target patch size in scene units (default: extent / 16)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--units", options->units, "Scene units: mm, cm, m, or metres per unit");
  cmd->add_flag("--json", options->json, "Print JSON instead of text");
  cmd->callback([options] { run_scene(*options); });
}

}  // namespace radbake::cli
