// The atlas at the user's density (--texels-per-unit) and page limit (--lightmap-max-size): sizes
// as computed from the chart footprints, and several pages, each chart on exactly one, when one
// page would exceed the limit.
#include <cmath>
#include <set>
#include <stdexcept>

#include <gtest/gtest.h>

#include "atlas_checks.h"
#include "lightmap/atlas.h"
#include "small_meshes.h"

namespace radbake::lightmap {
namespace {

using namespace testing;

// One 3 × 2 wall of 3 × 2 unit patches: at T texels per unit its footprint is (3T + 2) × (2T + 2)
// (floor of the extent plus half a texel each side, rounded up) and the atlas adds the 2-texel gap
// before and after it.
scene::PatchMesh one_wall() {
  scene::PatchMesh mesh;
  mesh.patch_size = 1.0;
  add_grid(mesh, 3, 2, {0, 0, 0}, {3, 0, 0}, {0, 2, 0});
  return mesh;
}

TEST(AtlasPages, TexelsPerUnitSetTheAtlasSizeAsComputed) {
  const scene::PatchMesh mesh = one_wall();
  for (const double t : {4.0, 10.0, 36.0}) {
    AtlasOptions options;
    options.texels_per_unit = t;
    const AtlasPages atlas = build_atlas_pages(mesh, options);
    ASSERT_EQ(atlas.pages.size(), 1u);
    const int footprint_w = static_cast<int>(std::floor(3 * t)) + 2, footprint_h = static_cast<int>(std::floor(2 * t)) + 2;
    EXPECT_EQ(atlas.pages[0].width, 2 + footprint_w + 2) << t;
    EXPECT_EQ(atlas.pages[0].height, 2 + footprint_h + 2) << t;
    EXPECT_EQ(atlas.texels_per_unit, t);
    // Every texel centre of the 3T × 2T surface is covered: 12 × 8 at 4, 30 × 20 at 10, 108 × 72 at 36.
    EXPECT_EQ(atlas.pages[0].covered_texels(),
              static_cast<std::size_t>(std::round(3 * t)) * static_cast<std::size_t>(std::round(2 * t)))
        << t;
  }
}

TEST(AtlasPages, AMaxSizeThatOneChartExceedsMakesSeveralPagesEachChartOnOne) {
  const scene::PatchMesh mesh = mixed_mesh();
  AtlasOptions options;
  options.texels_per_unit = 12.0;
  options.max_size = 1 << 14;
  const AtlasPages single = build_atlas_pages(mesh, options);
  ASSERT_EQ(single.pages.size(), 1u);
  // A limit below the one page's larger side, above the largest chart's slot.
  options.max_size = std::max(single.pages[0].width, single.pages[0].height) * 2 / 3;
  const AtlasPages paged = build_atlas_pages(mesh, options);
  ASSERT_GE(paged.pages.size(), 2u);
  EXPECT_EQ(paged.texels_per_unit, 12.0);  // the density is kept: only a chart too big for a page lowers it
  EXPECT_EQ(paged.charts(), single.charts());
  std::multiset<int> surfaces_charted;
  for (std::size_t p = 0; p < paged.pages.size(); ++p) {
    const Atlas& page = paged.pages[p];
    EXPECT_LE(page.width, options.max_size);
    EXPECT_LE(page.height, options.max_size);
    EXPECT_FALSE(page.charts.empty());
    for (const Chart& chart : page.charts)
      for (int s : chart.surfaces) {
        surfaces_charted.insert(s);
        EXPECT_EQ(paged.surface_page[static_cast<std::size_t>(s)], static_cast<int>(p));
      }
    EXPECT_TRUE(overlaps(page, mesh).empty()) << first_lines(overlaps(page, mesh));
    EXPECT_TRUE(gutter_violations(page, mesh, 2).empty()) << first_lines(gutter_violations(page, mesh, 2));
    EXPECT_TRUE(uvs_out_of_range(page, mesh).empty()) << first_lines(uvs_out_of_range(page, mesh));
    EXPECT_TRUE(bilinear_leaks(page, mesh).empty()) << first_lines(bilinear_leaks(page, mesh));
    EXPECT_TRUE(patches_without_texel(page, mesh).empty()) << first_lines(patches_without_texel(page, mesh));
  }
  // Every charted surface on exactly one page.
  std::set<int> solved;
  for (const scene::Patch& patch : mesh.patches) solved.insert(patch.surface);
  EXPECT_EQ(surfaces_charted, std::multiset<int>(solved.begin(), solved.end()));
  // Each vertex's UV is its own page's.
  const std::vector<int> vertex_page = paged.vertex_page(mesh);
  const std::vector<glm::dvec2> uv = paged.vertex_uv(mesh);
  for (std::size_t v = 0; v < uv.size(); ++v) {
    ASSERT_GE(vertex_page[v], 0);
    EXPECT_EQ(uv[v], paged.pages[static_cast<std::size_t>(vertex_page[v])].uv[v]);
  }
}

TEST(AtlasPages, OnlyAChartTooLargeForAPageLowersTheDensity) {
  const scene::PatchMesh mesh = one_wall();
  AtlasOptions options;
  options.texels_per_unit = 100.0;  // a 302 × 202 footprint
  options.max_size = 64;
  const AtlasPages atlas = build_atlas_pages(mesh, options);
  ASSERT_EQ(atlas.pages.size(), 1u);
  EXPECT_LT(atlas.texels_per_unit, 100.0);
  EXPECT_LE(atlas.pages[0].width, 64);
  EXPECT_LE(atlas.pages[0].height, 64);
}

TEST(AtlasPages, RefusesBadOptions) {
  const scene::PatchMesh mesh = mixed_mesh();
  EXPECT_THROW(build_atlas_pages(mesh, {0.0, 0, 2}), std::invalid_argument);
  EXPECT_THROW(build_atlas_pages(mesh, {-3.0, 512, 2}), std::invalid_argument);
  EXPECT_THROW(build_atlas_pages(mesh, {std::nan(""), 512, 2}), std::invalid_argument);
  EXPECT_THROW(build_atlas_pages(mesh, {4.0, 512, 2, 90.0}), std::invalid_argument);
}

}  // namespace
}  // namespace radbake::lightmap
