#include "lightmap/atlas.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "lightmap/chart_grouping.h"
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

namespace {

void check_options(const scene::PatchMesh& mesh, const AtlasOptions& options) {
  if (options.max_size < 1)
    throw std::invalid_argument("lightmap: the maximum atlas size must be at least 1, not " + std::to_string(options.max_size));
  if (options.padding < 2)
    throw std::invalid_argument("lightmap: the padding between charts must be at least 2 texels, not " +
                                std::to_string(options.padding));
  if (!std::isfinite(options.texels_per_unit) || options.texels_per_unit < 0.0)
    throw std::invalid_argument("lightmap: texels per unit must be finite and ≥ 0, not " +
                                std::to_string(options.texels_per_unit));
  if (!std::isfinite(options.chart_cone_degrees) || options.chart_cone_degrees < 0.0 || options.chart_cone_degrees >= 90.0)
    throw std::invalid_argument("lightmap: the chart cone must be in [0°, 90°), not " +
                                std::to_string(options.chart_cone_degrees));
  if (mesh.patches.empty()) throw std::invalid_argument("lightmap: the mesh has no patches to chart");
}

double asked_density(const scene::PatchMesh& mesh, const AtlasOptions& options) {
  if (options.texels_per_unit > 0.0) return options.texels_per_unit;
  if (!(mesh.patch_size > 0.0))
    throw std::invalid_argument("lightmap: the mesh has no patch size to derive a texel density from");
  return 4.0 / mesh.patch_size;
}

int surface_count(const scene::PatchMesh& mesh) {
  int count = 0;
  for (const scene::Patch& p : mesh.patches) count = std::max(count, p.surface + 1);
  for (int s : mesh.occluder_surfaces) count = std::max(count, s + 1);
  return count;
}

// The charts, framed, with their patches; placement comes later.
std::vector<Chart> make_charts(const scene::PatchMesh& mesh, double cone_degrees) {
  std::map<int, std::vector<int>> by_surface;
  for (std::size_t p = 0; p < mesh.patches.size(); ++p) by_surface[mesh.patches[p].surface].push_back(static_cast<int>(p));
  std::vector<Chart> charts;
  for (std::vector<int>& surfaces : group_chart_surfaces(mesh, cone_degrees)) {
    Chart chart;
    chart.surface = surfaces.front();
    for (int s : surfaces) {
      const std::vector<int>& patches = by_surface[s];
      chart.patches.insert(chart.patches.end(), patches.begin(), patches.end());
    }
    chart.surfaces = std::move(surfaces);
    chart.frame = chart_frame(mesh, chart.patches);
    charts.push_back(std::move(chart));
  }
  return charts;
}

// Lays `charts` (placed: footprint position and size known) into a page of its own and fills its
// texel maps and its charted vertices' UVs.
Atlas finish_page(const scene::PatchMesh& mesh, std::vector<Chart> charts, int surfaces, int width, int height, double density,
                  int padding) {
  Atlas atlas;
  atlas.width = width;
  atlas.height = height;
  atlas.texels_per_unit = density;
  atlas.charts = std::move(charts);
  atlas.surface_chart.assign(static_cast<std::size_t>(surfaces), -1);
  const int share = padding / 2;
  for (std::size_t i = 0; i < atlas.charts.size(); ++i) {
    Chart& chart = atlas.charts[i];
    for (int s : chart.surfaces) atlas.surface_chart[static_cast<std::size_t>(s)] = static_cast<int>(i);
    const TexelRect& f = chart.footprint;
    chart.cell = {f.x - share, f.y - share, f.width + 2 * share, f.height + 2 * share};
    // Centred in its footprint: at least ½ texel of margin, and a surface edge of whole-texel
    // length lands on texel edges rather than on texel centres.
    const glm::dvec2 extent = (chart.frame.max - chart.frame.min) * density;
    chart.origin = glm::dvec2(f.x, f.y) + (glm::dvec2(f.width, f.height) - extent) * 0.5;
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
  std::size_t on_page = 0;
  for (const Chart& chart : atlas.charts) on_page += chart.patches.size();
  atlas.patches_without_texel = static_cast<int>(on_page) -
                                static_cast<int>(std::count(has_texel.begin(), has_texel.end(), true));
  return atlas;
}

}  // namespace

std::size_t Atlas::covered_texels() const {
  return static_cast<std::size_t>(std::count_if(texel_patch.begin(), texel_patch.end(), [](int p) { return p >= 0; }));
}

Atlas build_atlas(const scene::PatchMesh& mesh, const AtlasOptions& options) {
  check_options(mesh, options);
  double density = asked_density(mesh, options);
  std::vector<Chart> charts = make_charts(mesh, options.chart_cone_degrees);

  // Lower the density until the layout fits (both sides shrink about linearly with it); once
  // every footprint is its smallest, 2 × 2, a lower density cannot help.
  Layout layout = lay_out(charts, density, options.padding);
  while (layout.width > options.max_size || layout.height > options.max_size) {
    if (std::all_of(layout.footprints.begin(), layout.footprints.end(), [](RectSize r) { return r.width == 2 && r.height == 2; }))
      throw std::invalid_argument("lightmap: " + std::to_string(charts.size()) + " charts do not fit an atlas of " +
                                  std::to_string(options.max_size) + " × " + std::to_string(options.max_size) +
                                  " texels at any density");
    const double ratio = static_cast<double>(options.max_size) / std::max(layout.width, layout.height);
    density *= std::min(0.95, ratio);
    layout = lay_out(charts, density, options.padding);
  }
  for (std::size_t i = 0; i < charts.size(); ++i)
    charts[i].footprint = {layout.placements[i].x, layout.placements[i].y, layout.footprints[i].width,
                           layout.footprints[i].height};
  return finish_page(mesh, std::move(charts), surface_count(mesh), layout.width, layout.height, density, options.padding);
}

AtlasPages build_atlas_pages(const scene::PatchMesh& mesh, const AtlasOptions& options) {
  check_options(mesh, options);
  double density = asked_density(mesh, options);
  std::vector<Chart> charts = make_charts(mesh, options.chart_cone_degrees);
  const int surfaces = surface_count(mesh);
  AtlasPages out;
  out.surface_page.assign(static_cast<std::size_t>(surfaces), -1);

  Layout layout = lay_out(charts, density, options.padding);
  if (layout.width <= options.max_size && layout.height <= options.max_size) {
    for (std::size_t i = 0; i < charts.size(); ++i)
      charts[i].footprint = {layout.placements[i].x, layout.placements[i].y, layout.footprints[i].width,
                             layout.footprints[i].height};
    for (const Chart& chart : charts)
      for (int s : chart.surfaces) out.surface_page[static_cast<std::size_t>(s)] = 0;
    out.texels_per_unit = density;
    out.pages.push_back(finish_page(mesh, std::move(charts), surfaces, layout.width, layout.height, density, options.padding));
    return out;
  }

  // Several pages: the gap left of and above everything, then slots of footprint + gap. Only a
  // chart too large for a page of its own lowers the density.
  const int room = options.max_size - options.padding;
  const auto largest_slot = [&] {
    int largest = 0;
    for (const RectSize& f : layout.footprints)
      largest = std::max({largest, f.width + options.padding, f.height + options.padding});
    return largest;
  };
  while (largest_slot() > room) {
    if (std::all_of(layout.footprints.begin(), layout.footprints.end(), [](RectSize r) { return r.width == 2 && r.height == 2; }))
      throw std::invalid_argument("lightmap: a chart does not fit a page of " + std::to_string(options.max_size) + " × " +
                                  std::to_string(options.max_size) + " texels at any density");
    density *= std::min(0.95, static_cast<double>(room) / largest_slot());
    layout = lay_out(charts, density, options.padding);
  }
  std::vector<RectSize> slots;
  for (const RectSize& f : layout.footprints) slots.push_back({f.width + options.padding, f.height + options.padding});
  const PagedPacking packing = pack_shelf_pages(slots, room, room);
  std::vector<std::vector<Chart>> paged(packing.pages.size());
  for (std::size_t i = 0; i < charts.size(); ++i) {
    const PagedPlacement& p = packing.placements[i];
    charts[i].footprint = {options.padding + p.at.x, options.padding + p.at.y, layout.footprints[i].width,
                           layout.footprints[i].height};
    for (int s : charts[i].surfaces) out.surface_page[static_cast<std::size_t>(s)] = p.page;
    paged[static_cast<std::size_t>(p.page)].push_back(std::move(charts[i]));
  }
  out.texels_per_unit = density;
  for (std::size_t page = 0; page < paged.size(); ++page)
    out.pages.push_back(finish_page(mesh, std::move(paged[page]), surfaces, options.padding + packing.pages[page].width,
                                    options.padding + packing.pages[page].height, density, options.padding));
  return out;
}

std::size_t AtlasPages::charts() const {
  std::size_t n = 0;
  for (const Atlas& page : pages) n += page.charts.size();
  return n;
}

std::vector<int> AtlasPages::vertex_page(const scene::PatchMesh& mesh) const {
  std::vector<int> page(mesh.positions.size(), -1);
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    const auto s = static_cast<std::size_t>(mesh.vertex_surface[v]);
    if (s < surface_page.size()) page[v] = surface_page[s];
  }
  return page;
}

std::vector<glm::dvec2> AtlasPages::vertex_uv(const scene::PatchMesh& mesh) const {
  std::vector<glm::dvec2> uv(mesh.positions.size(), glm::dvec2(0.0));
  const std::vector<int> page = vertex_page(mesh);
  for (std::size_t v = 0; v < uv.size(); ++v)
    if (page[v] >= 0) uv[v] = pages[static_cast<std::size_t>(page[v])].uv[v];
  return uv;
}

}  // namespace radbake::lightmap
