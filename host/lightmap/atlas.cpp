#include "lightmap/atlas.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "lightmap/nearest_texel.h"
#include "lightmap/patch_interpolation.h"
#include "lightmap/shelf_packer.h"

namespace radbake::lightmap {

namespace {

// Footprints at one density: sizes, and the packed layout if it fits.
struct Layout {
  std::vector<RectSize> footprints;
  std::vector<Placement> placements;  // footprint top-left corners in the atlas
  int width = 0, height = 0;
};

Layout lay_out(const std::vector<Chart>& charts, double density, int padding) {
  Layout layout;
  std::vector<RectSize> slots;
  double slot_area = 0.0;
  int widest = 0;
  for (const Chart& chart : charts) {
    const glm::dvec2 extent = (chart.frame.max - chart.frame.min) * density;
    // floor + 2: the surface plus at least half a texel each side, which bilinear reads.
    const RectSize footprint{static_cast<int>(std::floor(extent.x)) + 2, static_cast<int>(std::floor(extent.y)) + 2};
    layout.footprints.push_back(footprint);
    slots.push_back({footprint.width + padding, footprint.height + padding});  // the gap right and below
    slot_area += static_cast<double>(slots.back().width) * slots.back().height;
    widest = std::max(widest, slots.back().width);
  }
  // A strip about as wide as the charts' total area is tall: a roughly square atlas.
  const int strip = std::max(widest, static_cast<int>(std::ceil(std::sqrt(slot_area))));
  const Packing packing = pack_shelves(slots, strip);
  for (std::size_t i = 0; i < charts.size(); ++i) {
    const Placement p = packing.placements[i];
    layout.placements.push_back({padding + p.x, padding + p.y});  // the gap left of and above everything
    layout.width = std::max(layout.width, padding + p.x + slots[i].width);
  }
  layout.height = padding + packing.height;
  return layout;
}

PatchPolygon texel_polygon(const Atlas& atlas, const Chart& chart, const scene::PatchMesh& mesh, const scene::Patch& patch) {
  PatchPolygon polygon;
  polygon.count = patch.vertex_count;
  for (int k = 0; k < patch.vertex_count; ++k)
    polygon.corners[static_cast<std::size_t>(k)] = atlas.texel_position(
        chart, mesh.positions[static_cast<std::size_t>(patch.vertices[static_cast<std::size_t>(k)])]);
  return polygon;
}

void cover_texels(Atlas& atlas, const Chart& chart, const scene::PatchMesh& mesh) {
  for (int p : chart.patches) {
    const PatchPolygon polygon = texel_polygon(atlas, chart, mesh, mesh.patches[static_cast<std::size_t>(p)]);
    glm::dvec2 lo = polygon.corners[0], hi = polygon.corners[0];
    for (int k = 1; k < polygon.count; ++k) {
      lo = glm::min(lo, polygon.corners[static_cast<std::size_t>(k)]);
      hi = glm::max(hi, polygon.corners[static_cast<std::size_t>(k)]);
    }
    // Texels whose centre (x + ½) can lie in [lo, hi], clipped to the chart's footprint.
    const TexelRect& f = chart.footprint;
    const int x0 = std::max(f.x, static_cast<int>(std::floor(lo.x - 0.5))),
              x1 = std::min(f.x + f.width - 1, static_cast<int>(std::ceil(hi.x - 0.5)));
    const int y0 = std::max(f.y, static_cast<int>(std::floor(lo.y - 0.5))),
              y1 = std::min(f.y + f.height - 1, static_cast<int>(std::ceil(hi.y - 0.5)));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        int& owner =
            atlas.texel_patch[static_cast<std::size_t>(y) * static_cast<std::size_t>(atlas.width) + static_cast<std::size_t>(x)];
        if (owner < 0 && contains(polygon, {x + 0.5, y + 0.5})) owner = p;
      }
  }
}

// Every texel of the chart's cell takes its nearest covered texel of the same chart.
void dilate(Atlas& atlas, const Chart& chart) {
  const TexelRect& c = chart.cell;
  const auto atlas_index = [&](int x, int y) {
    return static_cast<std::size_t>(c.y + y) * static_cast<std::size_t>(atlas.width) + static_cast<std::size_t>(c.x + x);
  };
  std::vector<bool> covered(static_cast<std::size_t>(c.width) * static_cast<std::size_t>(c.height));
  for (int y = 0; y < c.height; ++y)
    for (int x = 0; x < c.width; ++x)
      covered[static_cast<std::size_t>(y * c.width + x)] = atlas.texel_patch[atlas_index(x, y)] >= 0;
  const std::vector<int> nearest = nearest_seed(covered, c.width, c.height);
  for (int y = 0; y < c.height; ++y)
    for (int x = 0; x < c.width; ++x) {
      const int n = nearest[static_cast<std::size_t>(y * c.width + x)];
      if (n >= 0) atlas.texel_source[atlas_index(x, y)] = static_cast<int>(atlas_index(n % c.width, n / c.width));
    }
}

}  // namespace

glm::dvec2 Atlas::texel_position(const Chart& chart, const glm::dvec3& point) const {
  // The frame's v runs up the surface, image rows run down.
  return chart.origin +
         glm::dvec2(glm::dot(point, chart.frame.u) - chart.frame.min.x, chart.frame.max.y - glm::dot(point, chart.frame.v)) *
             texels_per_unit;
}

Atlas build_atlas(const scene::PatchMesh& mesh, const AtlasOptions& options) {
  if (options.max_size < 1)
    throw std::invalid_argument("lightmap: the maximum atlas size must be at least 1, not " + std::to_string(options.max_size));
  if (options.padding < 2)
    throw std::invalid_argument("lightmap: the padding between charts must be at least 2 texels, not " +
                                std::to_string(options.padding));
  if (!std::isfinite(options.texels_per_unit) || options.texels_per_unit < 0.0)
    throw std::invalid_argument("lightmap: texels per unit must be finite and ≥ 0, not " +
                                std::to_string(options.texels_per_unit));
  if (mesh.patches.empty()) throw std::invalid_argument("lightmap: the mesh has no patches to chart");
  double density = options.texels_per_unit;
  if (density == 0.0) {
    if (!(mesh.patch_size > 0.0))
      throw std::invalid_argument("lightmap: the mesh has no patch size to derive a texel density from");
    density = 4.0 / mesh.patch_size;
  }

  // One chart per surface that has patches (occluders have none), in surface order.
  std::map<int, std::vector<int>> by_surface;
  int surface_count = 0;
  for (std::size_t p = 0; p < mesh.patches.size(); ++p) {
    by_surface[mesh.patches[p].surface].push_back(static_cast<int>(p));
    surface_count = std::max(surface_count, mesh.patches[p].surface + 1);
  }
  for (int s : mesh.occluder_surfaces) surface_count = std::max(surface_count, s + 1);
  Atlas atlas;
  atlas.surface_chart.assign(static_cast<std::size_t>(surface_count), -1);
  for (auto& [surface, patches] : by_surface) {
    Chart chart;
    chart.surface = surface;
    chart.frame = chart_frame(mesh, patches);
    chart.patches = std::move(patches);
    atlas.surface_chart[static_cast<std::size_t>(surface)] = static_cast<int>(atlas.charts.size());
    atlas.charts.push_back(std::move(chart));
  }

  // Lower the density until the layout fits (both sides shrink about linearly with it); once
  // every footprint is its smallest, 2 × 2, a lower density cannot help.
  Layout layout = lay_out(atlas.charts, density, options.padding);
  while (layout.width > options.max_size || layout.height > options.max_size) {
    if (std::all_of(layout.footprints.begin(), layout.footprints.end(), [](RectSize r) { return r.width == 2 && r.height == 2; }))
      throw std::invalid_argument("lightmap: " + std::to_string(atlas.charts.size()) + " charts do not fit an atlas of " +
                                  std::to_string(options.max_size) + " × " + std::to_string(options.max_size) +
                                  " texels at any density");
    const double ratio = static_cast<double>(options.max_size) / std::max(layout.width, layout.height);
    density *= std::min(0.95, ratio);
    layout = lay_out(atlas.charts, density, options.padding);
  }
  atlas.width = layout.width;
  atlas.height = layout.height;
  atlas.texels_per_unit = density;

  const int share = options.padding / 2;
  for (std::size_t i = 0; i < atlas.charts.size(); ++i) {
    Chart& chart = atlas.charts[i];
    const RectSize size = layout.footprints[i];
    chart.footprint = {layout.placements[i].x, layout.placements[i].y, size.width, size.height};
    chart.cell = {chart.footprint.x - share, chart.footprint.y - share, size.width + 2 * share, size.height + 2 * share};
    // Centred in its footprint: at least ½ texel of margin, and a surface edge of whole-texel
    // length lands on texel edges rather than on texel centres.
    const glm::dvec2 extent = (chart.frame.max - chart.frame.min) * density;
    chart.origin = glm::dvec2(chart.footprint.x, chart.footprint.y) + (glm::dvec2(size.width, size.height) - extent) * 0.5;
  }

  atlas.uv.assign(mesh.positions.size(), glm::dvec2(0.0));
  const glm::dvec2 size(atlas.width, atlas.height);
  for (const Chart& chart : atlas.charts)
    for (int p : chart.patches) {
      const scene::Patch& patch = mesh.patches[static_cast<std::size_t>(p)];
      for (int k = 0; k < patch.vertex_count; ++k) {
        const auto v = static_cast<std::size_t>(patch.vertices[static_cast<std::size_t>(k)]);
        atlas.uv[v] = atlas.texel_position(chart, mesh.positions[v]) / size;
      }
    }

  const std::size_t texels = static_cast<std::size_t>(atlas.width) * static_cast<std::size_t>(atlas.height);
  atlas.texel_patch.assign(texels, -1);
  atlas.texel_source.assign(texels, -1);
  for (const Chart& chart : atlas.charts) {
    cover_texels(atlas, chart, mesh);
    dilate(atlas, chart);
  }
  std::vector<bool> has_texel(mesh.patches.size(), false);
  for (int p : atlas.texel_patch)
    if (p >= 0) has_texel[static_cast<std::size_t>(p)] = true;
  atlas.patches_without_texel = static_cast<int>(std::count(has_texel.begin(), has_texel.end(), false));
  return atlas;
}

}  // namespace radbake::lightmap
