#include "bake/display_stage.h"

#include "display/vertex_radiosity.h"
#include "export/scene_glb.h"
#include "image/image.h"
#include "io/atomic_file.h"
#include "lightmap/atlas.h"
#include "lightmap/bake.h"
#include "render/choose_camera.h"
#include "render/rasteriser.h"
#include "render/view_triangles.h"

namespace radbake::bake {

nlohmann::json write_display(const std::filesystem::path& dir, const scene::Scene& scene, const scene::PatchMesh& mesh,
                             const std::vector<glm::dvec3>& radiosity, const DisplayOptions& options) {
  // The camera first: a bad one is the user's mistake and should fail before any work.
  const std::vector<render::ViewTriangle> triangles = render::view_triangles(scene, mesh);
  const double aspect = static_cast<double>(options.view_width) / options.view_height;
  const render::ChosenCamera camera = render::choose_camera(scene, mesh, triangles, options.camera, aspect);

  const std::vector<glm::dvec3> vertex = display::vertex_radiosity(mesh, radiosity);

  lightmap::AtlasOptions atlas_options;
  atlas_options.texels_per_unit = options.lightmap_texels_per_patch / mesh.patch_size;
  const lightmap::Atlas atlas = lightmap::build_atlas(mesh, atlas_options);
  lightmap::LightmapValues values;
  values.per_vertex = vertex;
  values.per_patch = radiosity;
  const image::LinearImage lightmap = lightmap::bake_lightmap(atlas, mesh, values, lightmap::Shading::smooth);

  // One exposure for every picture of the bake, from the lightmap (it shows every surface once, in
  // proportion to its area), so the view, the atlas and the glb agree.
  const image::ToneMap tone{image::auto_exposure(lightmap), image::ToneCurve::clamp};
  const std::vector<std::uint8_t> lightmap_png = image::encode_png_srgb(lightmap, tone);
  write_file_atomically(dir / "lightmap.png", [&](std::ostream& s) {
    s.write(reinterpret_cast<const char*>(lightmap_png.data()), static_cast<std::streamsize>(lightmap_png.size()));
  });
  image::write_exr(dir / "lightmap.exr", lightmap);

  render::RenderOptions render_options;
  render_options.width = options.view_width;
  render_options.height = options.view_height;
  const image::LinearImage view = render::render_view(mesh, triangles, vertex, camera.camera, render_options);
  image::write_png_srgb(dir / "view.png", view, tone);

  exporter::write_scene_glb(dir / "scene.glb", scene, mesh, {vertex, atlas.uv, lightmap_png, tone});

  return {{"files", {"view.png", "lightmap.png", "lightmap.exr", "scene.glb"}},
          {"tone_map", {{"exposure", tone.exposure}, {"curve", "clamp"}, {"text", image::to_string(tone)}}},
          {"camera", {{"source", camera.description}, {"value", render::to_string(camera.camera)}}},
          {"view", {{"width", view.width}, {"height", view.height}}},
          {"lightmap",
           {{"width", atlas.width},
            {"height", atlas.height},
            {"charts", atlas.charts.size()},
            {"texels_per_unit", atlas.texels_per_unit},
            {"patches_without_texel", atlas.patches_without_texel},
            {"shading", "smooth (vertex radiosity interpolated in each patch), edges dilated"},
            {"uv", "TEXCOORD_1 in scene.glb; origin top left, v down"}}}};
}

}  // namespace radbake::bake
