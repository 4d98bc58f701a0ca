#include "bake/scene_stage.h"

#include <stdexcept>

#include <glm/glm.hpp>

#include "bake/json_keys.h"
#include "formfactor/from_mesh.h"
#include "scene/load_scene.h"
#include "scene/units.h"

namespace radbake::bake {
namespace {

const char* units_source_name(scene::UnitsSource s) {
  switch (s) {
    case scene::UnitsSource::format: return "format";
    case scene::UnitsSource::option: return "option";
    case scene::UnitsSource::guessed: return "guessed";
  }
  return "?";
}

std::array<double, 3> triple(const glm::dvec3& v) { return {v.x, v.y, v.z}; }

std::vector<TextureReport> texture_reports(const scene::Scene& scene, const scene::PatchMesh& mesh) {
  std::vector<TextureReport> out;
  std::vector<int> report_of(scene.materials.size(), -1);
  std::vector<glm::dvec3> weighted;
  std::vector<double> area;
  for (const scene::Patch& p : mesh.patches) {
    if (!p.textured_reflectance) continue;
    const scene::Material& m = scene.materials.at(static_cast<std::size_t>(p.material));
    int& r = report_of[static_cast<std::size_t>(p.material)];
    if (r < 0) {
      const scene::Texture& t = scene.textures.at(static_cast<std::size_t>(m.texture));
      r = static_cast<int>(out.size());
      out.push_back({.material = m.name,
                     .texture = t.path,
                     .width = t.width,
                     .height = t.height,
                     .factor = triple(m.reflectance),
                     .texel_mean = triple(t.mean())});
      weighted.emplace_back(0.0);
      area.push_back(0.0);
    }
    const auto i = static_cast<std::size_t>(r);
    ++out[i].patches;
    weighted[i] += p.area * *p.textured_reflectance;
    area[i] += p.area;
    if (glm::any(glm::greaterThanEqual(*p.textured_reflectance, glm::dvec3(scene.max_reflectance)))) ++out[i].patches_at_ceiling;
  }
  for (std::size_t i = 0; i < out.size(); ++i) out[i].mean_reflectance = triple(weighted[i] / area[i]);
  return out;
}

}  // namespace

LoadedScene run_load_stage(const std::filesystem::path& file, const std::string& units) {
  scene::LoadOptions load;
  if (!units.empty()) load.metres_per_unit = scene::parse_units(units);
  scene::LoadResult loaded = scene::load_scene(file, load);
  LoadedScene r{std::move(loaded.scene), {}};
  for (const scene::Diagnostic& d : loaded.warnings) r.warnings.push_back(scene::to_string(d));
  return r;
}

MeshedScene run_mesh_stage(const std::filesystem::path& file, const scene::Scene& scene, double patch_size,
                           double contact_grading) {
  scene::PatchMesh mesh = scene::mesh_scene(scene, {.patch_size = patch_size, .contact_grading = contact_grading});
  if (mesh.patches.empty()) throw std::invalid_argument(file.string() + ": no surface reflects or emits: nothing to solve");
  FormFactorScene ff_scene = form_factor_scene(mesh);
  return {std::move(mesh), std::move(ff_scene)};
}

SceneReport scene_report(const std::filesystem::path& file, const LoadedScene& loaded, const scene::PatchMesh& mesh,
                         double patch_size, double contact_grading) {
  const scene::Scene& scene = loaded.scene;
  SceneReport r;
  r.file = file.string();
  r.metres_per_unit = scene.metres_per_unit;
  r.units_source = units_source_name(scene.units_source);
  r.surfaces = scene.surfaces.size();
  r.occluder_surfaces = mesh.occluder_surfaces.size();
  r.occluder_faces = mesh.occluder_faces.size();
  r.patch_size = patch_size;
  r.contact_grading = contact_grading;
  r.patches = mesh.patches.size();
  r.channels = mesh.channel_count();
  r.warnings = loaded.warnings;
  r.reflectance_ceiling = scene::LoadOptions{}.max_reflectance;  // what run_load_stage clamped to
  for (int s : mesh.occluder_surfaces)
    r.surfaces_dropped.push_back(
        {scene.surfaces.at(static_cast<std::size_t>(s)).name, "neither reflects nor emits: blocks light only, not solved"});
  r.textures = texture_reports(scene, mesh);
  r.patches_solved = mesh.patches.size();
  return r;
}

std::vector<SurfaceReport> surface_reports(const scene::Scene& scene, const scene::PatchMesh& mesh) {
  std::vector<SurfaceReport> out;
  for (std::size_t i = 0; i < scene.surfaces.size(); ++i) {
    const scene::Surface& s = scene.surfaces[i];
    out.push_back({.index = static_cast<int>(i),
                   .name = s.name,
                   .material = scene.materials.at(static_cast<std::size_t>(s.material)).name,
                   .area = s.area});
  }
  for (const scene::Patch& p : mesh.patches) ++out.at(static_cast<std::size_t>(p.surface)).elements;
  for (int s : mesh.occluder_surfaces) out.at(static_cast<std::size_t>(s)).dropped = true;
  return out;
}

void to_json(nlohmann::json& j, const SurfaceReport& r) {
  j = {{"index", r.index},       {"name", r.name},     {"material", r.material}, {"area", r.area},
       {"elements", r.elements}, {"culled", r.culled}, {"dropped", r.dropped}};
}

void from_json(const nlohmann::json& j, SurfaceReport& r) {
  read_keys(j, "index", r.index, "name", r.name, "material", r.material, "area", r.area, "elements", r.elements, "culled",
            r.culled, "dropped", r.dropped);
}

void to_json(nlohmann::json& j, const TextureReport& r) {
  j = {{"material", r.material},
       {"texture", r.texture},
       {"width", r.width},
       {"height", r.height},
       {"patches", r.patches},
       {"factor", r.factor},
       {"texel_mean", r.texel_mean},
       {"mean_reflectance", r.mean_reflectance},
       {"patches_at_ceiling", r.patches_at_ceiling}};
}

void from_json(const nlohmann::json& j, TextureReport& r) {
  read_keys(j, "material", r.material, "texture", r.texture, "width", r.width, "height", r.height, "patches", r.patches, "factor",
            r.factor, "texel_mean", r.texel_mean, "mean_reflectance", r.mean_reflectance, "patches_at_ceiling",
            r.patches_at_ceiling);
}

void to_json(nlohmann::json& j, const SceneReport& r) {
  nlohmann::json dropped = nlohmann::json::array();
  for (const DroppedSurface& d : r.surfaces_dropped) dropped.push_back({{"surface", d.surface}, {"reason", d.reason}});
  j = {{"file", r.file},
       {"units", {{"metres_per_unit", r.metres_per_unit}, {"source", r.units_source}}},
       {"surfaces", r.surfaces},
       {"occluder_surfaces", r.occluder_surfaces},
       {"occluder_faces", r.occluder_faces},
       {"patch_size", r.patch_size},
       {"contact_grading", r.contact_grading},
       {"patches", r.patches},
       {"channels", r.channels},
       {"warnings", r.warnings},
       {"reflectance_ceiling", r.reflectance_ceiling},
       {"surfaces_dropped", dropped},
       {"patches_solved", r.patches_solved}};
  if (!r.textures.empty()) j["textures"] = r.textures;  // only a scene with textures has the key
  if (r.culled) j["culled"] = *r.culled;
}

void from_json(const nlohmann::json& j, SceneReport& r) {
  read_keys(j, "file", r.file, "surfaces", r.surfaces, "occluder_surfaces", r.occluder_surfaces, "occluder_faces",
            r.occluder_faces, "patch_size", r.patch_size, "patches", r.patches, "channels", r.channels, "warnings", r.warnings,
            "reflectance_ceiling", r.reflectance_ceiling, "patches_solved", r.patches_solved);
  r.contact_grading = j.value("contact_grading", 0.0);  // absent in reports from before the grading
  read_keys(j.at("units"), "metres_per_unit", r.metres_per_unit, "source", r.units_source);
  r.surfaces_dropped.clear();
  for (const nlohmann::json& d : j.at("surfaces_dropped")) {
    DroppedSurface& dropped = r.surfaces_dropped.emplace_back();
    read_keys(d, "surface", dropped.surface, "reason", dropped.reason);
  }
  r.textures.clear();
  if (j.contains("textures")) r.textures = j["textures"].get<std::vector<TextureReport>>();
  r.culled.reset();
  if (j.contains("culled")) r.culled = j["culled"].get<CullReport>();
}

}  // namespace radbake::bake
