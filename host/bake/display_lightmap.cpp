#include "bake/display_lightmap.h"

#include "lightmap/atlas.h"
#include "lightmap/bake.h"
#include "lightmap/scene_uv_layout.h"

namespace radbake::bake {

namespace {

double density(const scene::PatchMesh& mesh, const LightmapSettings& s) {
  return s.texels_per_unit > 0 ? s.texels_per_unit : 4.0 / mesh.patch_size;
}

nlohmann::json common_report(const DisplayLightmap& out, const LightmapSettings& s, double asked, double used,
                             std::size_t covered, int without_texel) {
  std::size_t all = 0;
  nlohmann::json pages = nlohmann::json::array();
  for (std::size_t p = 0; p < out.pages.size(); ++p) {
    all += static_cast<std::size_t>(out.pages[p].width) * static_cast<std::size_t>(out.pages[p].height);
    pages.push_back(
        {{"png", out.png_names[p]}, {"exr", out.exr_names[p]}, {"width", out.pages[p].width}, {"height", out.pages[p].height}});
  }
  return {{"uv", s.uv},
          {"pages", pages},
          {"texels_per_unit", used},
          {"texels_per_unit_asked", asked},
          {"texels_per_unit_source", s.texels_per_unit_source.empty() ? "4 across a patch" : s.texels_per_unit_source},
          {"max_size", s.max_size},
          {"covered_texels", covered},
          {"texels", all},
          {"atlas_use", all ? static_cast<double>(covered) / static_cast<double>(all) : 0.0},
          {"patches_without_texel", without_texel},
          {"shading", "smooth (vertex radiosity interpolated in each patch), edges dilated"},
          {"uv_in_glb", "TEXCOORD_1 in scene.glb; origin top left, v down"}};
}

void name_pages(DisplayLightmap& out) {
  for (std::size_t p = 0; p < out.pages.size(); ++p) {
    const std::string stem = out.pages.size() == 1 ? "lightmap" : "lightmap-" + std::to_string(p);
    out.png_names.push_back(stem + ".png");
    out.exr_names.push_back(stem + ".exr");
  }
}

DisplayLightmap from_scene_uvs(const scene::Scene& scene, const scene::PatchMesh& mesh, const std::vector<glm::dvec3>& vertex,
                               const LightmapSettings& s) {
  const lightmap::SceneUvLayout layout = lightmap::build_scene_uv_layout(scene, mesh, density(mesh, s), s.max_size);
  DisplayLightmap out;
  lightmap::LightmapValues values;
  values.per_vertex = vertex;
  out.pages.push_back(lightmap::bake_scene_uv_lightmap(layout, mesh, values, lightmap::Shading::smooth));
  name_pages(out);
  out.vertex_uv = layout.vertex_uv;
  out.vertex_page.assign(mesh.positions.size(), -1);
  for (const scene::Patch& p : mesh.patches)
    for (int k = 0; k < p.vertex_count; ++k)
      out.vertex_page[static_cast<std::size_t>(p.vertices[static_cast<std::size_t>(k)])] = 0;
  std::size_t covered = 0;
  for (int t : layout.texel_patch) covered += t >= 0;
  out.report = common_report(out, s, density(mesh, s), layout.texels_per_unit, covered, layout.patches_without_texel);
  out.report["uv_source"] = scene.lightmap_uv_attribute == "vt" ? "the file's vt (v flipped: OBJ's v runs up the image)"
                                                                : "the file's " + scene.lightmap_uv_attribute;
  out.report["uv_overlap_fraction"] = layout.overlap_fraction;
  out.report["uv_overlap_limit"] = lightmap::kMaxUvOverlap;
  out.report["patches_across_uv_seam"] = layout.patches_across_seam;
  return out;
}

DisplayLightmap from_atlas(const scene::PatchMesh& mesh, const std::vector<glm::dvec3>& vertex, const LightmapSettings& s) {
  lightmap::AtlasOptions options;
  options.texels_per_unit = density(mesh, s);
  options.max_size = s.max_size;
  const lightmap::AtlasPages atlas = lightmap::build_atlas_pages(mesh, options);
  DisplayLightmap out;
  lightmap::LightmapValues values;
  values.per_vertex = vertex;
  std::size_t covered = 0;
  int without_texel = 0;
  for (const lightmap::Atlas& page : atlas.pages) {
    out.pages.push_back(lightmap::bake_lightmap(page, mesh, values, lightmap::Shading::smooth));
    covered += page.covered_texels();
    without_texel += page.patches_without_texel;
  }
  name_pages(out);
  out.vertex_uv = atlas.vertex_uv(mesh);
  out.vertex_page = atlas.vertex_page(mesh);
  out.report = common_report(out, s, options.texels_per_unit, atlas.texels_per_unit, covered, without_texel);
  out.report["uv_source"] = "generated: charts of surfaces of one material whose normals stay within " +
                            std::to_string(static_cast<int>(options.chart_cone_degrees)) + "° of the chart's mean";
  out.report["charts"] = atlas.charts();
  for (std::size_t p = 0; p < atlas.pages.size(); ++p) out.report["pages"][p]["charts"] = atlas.pages[p].charts.size();
  return out;
}

}  // namespace

DisplayLightmap make_display_lightmap(const scene::Scene& scene, const scene::PatchMesh& mesh,
                                      const std::vector<glm::dvec3>& vertex_radiosity, const LightmapSettings& settings) {
  return settings.uv == "scene" ? from_scene_uvs(scene, mesh, vertex_radiosity, settings)
                                : from_atlas(mesh, vertex_radiosity, settings);
}

void check_display_lightmap(const scene::Scene& scene, const scene::PatchMesh& mesh, const LightmapSettings& settings) {
  if (settings.uv == "scene") lightmap::build_scene_uv_layout(scene, mesh, density(mesh, settings), settings.max_size);
}

}  // namespace radbake::bake
