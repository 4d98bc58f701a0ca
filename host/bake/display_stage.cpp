#include "bake/display_stage.h"

#include <algorithm>
#include <span>
#include <utility>

#include "bake/json_keys.h"
#include "display/vertex_radiosity.h"
#include "export/scene_glb.h"
#include "image/image.h"
#include "io/atomic_file.h"
#include "bake/display_lightmap.h"
#include "render/choose_camera.h"
#include "render/rasteriser.h"
#include "render/view_triangles.h"

namespace radbake::bake {
namespace {

// The exposure of every picture of a bake: the 99th percentile, by area, of the luminance of the
// patches that do not emit maps to 0.9, so the lit scene fills the range and the lights clip to
// white whatever their emission (a light a few hundred thousand times the walls, or a light that
// covers more than 1 % of the atlas, would otherwise set it and leave the room black).
double bake_exposure(const scene::Scene& scene, const scene::PatchMesh& mesh, const std::vector<glm::dvec3>& radiosity,
                     const image::LinearImage& lightmap) {
  std::vector<std::pair<double, double>> lum_area;
  double total = 0;
  for (std::size_t k = 0; k < mesh.patches.size(); ++k) {
    const scene::Patch& p = mesh.patches[k];
    const glm::dvec3 e = scene.materials.at(static_cast<std::size_t>(p.material)).emission;
    if (e.x > 0 || e.y > 0 || e.z > 0) continue;
    const glm::dvec3& b = radiosity[k];
    const double lum = 0.2126 * b.x + 0.7152 * b.y + 0.0722 * b.z;  // Rec. 709, as image::auto_exposure
    if (lum <= 0) continue;
    lum_area.emplace_back(lum, p.area);
    total += p.area;
  }
  if (lum_area.empty()) return image::auto_exposure(lightmap);
  std::sort(lum_area.begin(), lum_area.end());
  double below = 0;
  for (const auto& [lum, area] : lum_area)
    if ((below += area) >= 0.99 * total) return 0.9 / lum;
  return 0.9 / lum_area.back().first;
}

}  // namespace

DisplayReport write_display(const std::filesystem::path& dir, const scene::Scene& scene, const scene::PatchMesh& mesh,
                            const std::vector<glm::dvec3>& radiosity, const DisplayOptions& options) {
  // The camera first: a bad one is the user's mistake and should fail before any work.
  const std::vector<render::ViewTriangle> triangles = render::view_triangles(scene, mesh);
  const double aspect = static_cast<double>(options.view_width) / options.view_height;
  const render::ChosenCamera camera = render::choose_camera(scene, mesh, triangles, options.camera, aspect);

  const std::vector<glm::dvec3> vertex = display::vertex_radiosity(mesh, radiosity);

  const DisplayLightmap lightmap = make_display_lightmap(scene, mesh, vertex, options.lightmap);

  // One exposure for every picture of the bake, so the view, the atlas and the glb agree.
  const image::ToneMap tone{bake_exposure(scene, mesh, radiosity, lightmap.pages.front()), image::ToneCurve::clamp};
  std::vector<std::vector<std::uint8_t>> pngs;
  for (std::size_t p = 0; p < lightmap.pages.size(); ++p) {
    pngs.push_back(image::encode_png_srgb(lightmap.pages[p], tone));
    write_file_atomically(dir / lightmap.png_names[p], [&](std::ostream& s) {
      s.write(reinterpret_cast<const char*>(pngs.back().data()), static_cast<std::streamsize>(pngs.back().size()));
    });
    image::write_exr(dir / lightmap.exr_names[p], lightmap.pages[p]);
  }

  render::RenderOptions render_options;
  render_options.width = options.view_width;
  render_options.height = options.view_height;
  const image::LinearImage view = render::render_view(mesh, triangles, vertex, camera.camera, render_options);
  image::write_png_srgb(dir / "view.png", view, tone);
  // The same view in linear float, before exposure and clipping: what a compositor or a comparison
  // of two bakes needs (radbake bench's image difference reads it).
  image::write_exr(dir / "view.exr", view);

  std::vector<std::span<const std::uint8_t>> png_spans(pngs.begin(), pngs.end());
  exporter::write_scene_glb(dir / "scene.glb", scene, mesh, {vertex, lightmap.vertex_uv, png_spans, tone, lightmap.vertex_page});

  std::vector<std::string> files{"view.png"};
  for (std::size_t p = 0; p < lightmap.pages.size(); ++p)
    files.push_back(lightmap.png_names[p]), files.push_back(lightmap.exr_names[p]);
  files.insert(files.end(), {"scene.glb", "view.exr"});
  return {.files = files,
          .exposure = tone.exposure,
          .tone_map_text = image::to_string(tone),
          .camera_source = camera.description,
          .camera = render::to_string(camera.camera),
          .view_width = view.width,
          .view_height = view.height,
          .lightmap = lightmap.report};
}

void to_json(nlohmann::json& j, const DisplayReport& r) {
  j = {{"files", r.files},
       {"tone_map", {{"exposure", r.exposure}, {"curve", "clamp"}, {"text", r.tone_map_text}}},
       {"camera", {{"source", r.camera_source}, {"value", r.camera}}},
       {"view", {{"width", r.view_width}, {"height", r.view_height}}},
       {"lightmap", r.lightmap}};
}

void from_json(const nlohmann::json& j, DisplayReport& r) {
  j.at("files").get_to(r.files);
  read_keys(j.at("tone_map"), "exposure", r.exposure, "text", r.tone_map_text);
  read_keys(j.at("camera"), "source", r.camera_source, "value", r.camera);
  read_keys(j.at("view"), "width", r.view_width, "height", r.view_height);
  r.lightmap = j.at("lightmap");
}

}  // namespace radbake::bake
