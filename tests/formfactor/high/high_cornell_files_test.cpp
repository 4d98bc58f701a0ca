// The Cornell box files (the project's, and both shared ones) through high, against the ray caster
// with the same samples: the patches whose rows come out zero are the same for both (high traces a
// pair only where its blocker test finds something, so a blocker it missed would leave a row
// non-zero that the ray caster zeroes), there are some, and each is a floor patch whose centre is
// inside a block's footprint. Reciprocity holds to rounding.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include <glm/common.hpp>

#include "formfactor/from_mesh.h"
#include "formfactor/high/high.h"
#include "formfactor/raycast/raycast.h"
#include "scene/load_scene.h"
#include "scene/mesher.h"

namespace radbake::formfactor {
namespace {

struct Case {
  std::string path;
  double patch_size;
};

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::vector<int> zero_rows(const FormFactorMatrix& f) {
  std::vector<int> rows;
  for (int i = 0; i < f.patch_count; ++i) {
    bool zero = true;
    for (int j = 0; j < f.patch_count && zero; ++j) zero = f(i, j) == 0.0;
    if (zero) rows.push_back(i);
  }
  return rows;
}

class HighCornellFiles : public ::testing::TestWithParam<Case> {};

TEST_P(HighCornellFiles, ZeroRowsAreFloorPatchesUnderABlockAndAgreeWithTheRayCaster) {
  const scene::LoadResult loaded = scene::load_scene(GetParam().path);
  const scene::PatchMesh mesh = scene::mesh_scene(loaded.scene, {GetParam().patch_size});
  const FormFactorScene s = form_factor_scene(mesh);

  // Each block's footprint as the box of its vertices in the floor's plane (y is up in all three);
  // a block is every surface of one name (the loader makes a surface of each face).
  std::map<std::string, std::pair<glm::dvec3, glm::dvec3>> footprints;
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    const std::string name = lower(loaded.scene.surfaces[static_cast<std::size_t>(mesh.vertex_surface[v])].name);
    if (name.find("block") == std::string::npos && name.find("box") == std::string::npos) continue;
    auto [it, fresh] = footprints.try_emplace(name, mesh.positions[v], mesh.positions[v]);
    it->second = {glm::min(it->second.first, mesh.positions[v]), glm::max(it->second.second, mesh.positions[v])};
  }
  ASSERT_EQ(footprints.size(), 2u);

  HighOptions h;
  h.samples_per_pair = 4;
  const FormFactorMatrix high = high_form_factors(s, h);
  RaycastOptions r;
  r.samples_per_pair = 4;
  const FormFactorMatrix ray = raycast_form_factors(s, r);

  const std::vector<int> zero = zero_rows(high);
  EXPECT_EQ(zero, zero_rows(ray));
  EXPECT_FALSE(zero.empty());
  for (int i : zero) {
    const scene::Patch& p = mesh.patches[static_cast<std::size_t>(i)];
    EXPECT_EQ(lower(loaded.scene.surfaces[static_cast<std::size_t>(p.surface)].name), "floor") << i;
    const bool under = std::any_of(footprints.begin(), footprints.end(), [&](const auto& named) {
      const auto& b = named.second;
      return p.centroid.x > b.first.x && p.centroid.x < b.second.x && p.centroid.z > b.first.z && p.centroid.z < b.second.z;
    });
    EXPECT_TRUE(under) << i;
  }
  for (int i = 0; i < high.patch_count; ++i)
    for (int j = i + 1; j < high.patch_count; ++j) {
      const double a = s.patches[static_cast<std::size_t>(i)].area * high(i, j);
      const double b = s.patches[static_cast<std::size_t>(j)].area * high(j, i);
      ASSERT_LE(std::fabs(a - b), 4e-16 * std::max(a, b)) << i << " " << j;
    }
}

INSTANTIATE_TEST_SUITE_P(Scenes, HighCornellFiles,
                         ::testing::Values(Case{RADBAKE_PROJECT_SCENES "/cornell-box.obj", 55.0},
                                           Case{RADBAKE_SHARED_SCENES "/cornell_box.obj", 55.0},
                                           Case{RADBAKE_SHARED_SCENES "/CornellBox-Original.obj", 0.2}));

}  // namespace
}  // namespace radbake::formfactor
