// A two-level bake (bake/element_stage.h, --elements K) end to end on the emulator: the elements
// are displayed and kept, their radiosities are the firmware's gather of the solved patches
// (bit-identical to the gather in-process), each patch's elements average to about the patch,
// and the stage rule holds: a material change re-solves and re-gathers from cached element rows,
// a view change re-displays only.
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "bake/baker.h"
#include "bake/element_stage.h"
#include "bake/scene_stage.h"
#include "bake_folder.h"
#include "scene/load_scene.h"
#include "test_support.h"

namespace radbake::bake {
namespace {

using scene::testing::fresh_temp_dir;
using testing::radiosity_of;
using testing::small_bake;

// A closed unit room, its ceiling emitting: nothing stands between any two patches, so the exact
// kernel gives the patch matrix and the element rows to the last digits, whichever level.
std::filesystem::path closed_room(const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  scene::testing::write_file(dir, "room.mtl", "newmtl wall\nKd 0.5 0.6 0.7\nnewmtl lamp\nKd 0.5 0.5 0.5\nKe 1 1 1\n");
  std::string obj = "mtllib room.mtl\n";
  for (int x = 0; x < 2; ++x)
    for (int y = 0; y < 2; ++y)
      for (int z = 0; z < 2; ++z) obj += "v " + std::to_string(x) + " " + std::to_string(y) + " " + std::to_string(z) + "\n";
  // Vertex x·4 + y·2 + z + 1; each face counter-clockwise seen from inside.
  obj += "usemtl wall\nf 1 5 7 3\nf 1 2 6 5\nf 5 6 8 7\nf 1 3 4 2\nf 2 4 8 6\nusemtl lamp\nf 3 7 8 4\n";
  return scene::testing::write_file(dir, "room.obj", obj);
}

TEST(ElementsBake, ElementsAreGatheredOnTheTargetKeptAndShown) {
  const auto dir = fresh_temp_dir();
  BakeOptions patches_only = small_bake(dir / "patches", dir / "cache");
  patches_only.scene = closed_room(dir / "scene");
  patches_only.patch_size = 0.25;
  const BakeResult base = Baker().bake(patches_only);
  const std::vector<glm::dvec3> patch_b = radiosity_of(dir / "patches");

  BakeOptions o = patches_only;
  o.out = dir / "out";
  o.elements = 3;
  const BakeResult r = Baker().bake(o);
  EXPECT_EQ(r.report.stages.ran(),
            (std::vector<std::string>{"load", "mesh", "elements", "capacity", "element_rows", "quantise", "solve", "gather",
                                      "display"}));  // the patch-level matrix from the cache
  const ElementsReport e = r.report.sections.get<ElementsReport>("elements");
  EXPECT_EQ(e.per_side, 3);
  EXPECT_EQ(e.patches, 96u);
  EXPECT_EQ(e.elements, 9 * e.patches);
  EXPECT_EQ(e.gathered_on, "target");
  EXPECT_EQ(e.rows_cache, "miss");
  EXPECT_EQ(e.saturations, 0u);
  EXPECT_EQ(e.pairs_traced, 0u);  // nothing in the way
  EXPECT_NEAR(e.max_row_sum, 1.0, 1e-9);
  EXPECT_GT(e.link.bytes_sent, e.row_bytes / 2);  // the rows crossed the link (zero runs at most halve them)
  EXPECT_EQ(r.report.link.bytes_sent_by_request.count("gather"), 1u);
  // Each patch's elements average to the patch (F_ps is the area mean of its elements' rows), up
  // to the solve's tolerance and the rounding.
  const std::vector<glm::dvec3> element_b = radiosity_of(dir / "out");
  ASSERT_EQ(element_b.size(), e.elements);
  const scene::LoadResult loaded = scene::load_scene(o.scene);
  const scene::PatchMesh mesh = run_mesh_stage(o.scene, loaded.scene, *o.patch_size).mesh;
  ASSERT_EQ(mesh.patches.size(), patch_b.size());
  const scene::ElementMesh em = scene::subdivide_patches(mesh, 3);
  std::vector<glm::dvec3> mean(mesh.patches.size(), glm::dvec3{0.0});
  for (std::size_t k = 0; k < em.mesh.patches.size(); ++k)
    mean[static_cast<std::size_t>(em.parent[k])] += element_b[k] * em.mesh.patches[k].area /
                                                    mesh.patches[static_cast<std::size_t>(em.parent[k])].area;
  for (std::size_t p = 0; p < mesh.patches.size(); ++p)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(mean[p][c], patch_b[p][c], 1e-3 * patch_b[p][c]) << p;
  // The elements vary across a patch (a wall is brighter near the lamp), which is what they are for.
  double spread = 0;
  for (std::size_t k = 0; k < em.mesh.patches.size(); ++k)
    spread = std::max(spread, std::abs(element_b[k].x - patch_b[static_cast<std::size_t>(em.parent[k])].x) /
                                  patch_b[static_cast<std::size_t>(em.parent[k])].x);
  EXPECT_GT(spread, 0.01);
  // patches.csv lists the elements.
  std::ifstream csv(r.out / "patches.csv");
  std::size_t lines = 0;
  for (std::string line; std::getline(csv, line);) ++lines;
  EXPECT_EQ(lines, e.elements + 1);
}

TEST(ElementsBake, AMaterialChangeRegathersFromCachedRowsAndAViewChangeRedisplaysOnly) {
  const auto dir = fresh_temp_dir();
  BakeOptions o = small_bake(dir / "out", dir / "cache");
  o.elements = 2;
  o.scene = dir / "scene" / "cornell-box.obj";
  std::filesystem::create_directories(dir / "scene");
  std::filesystem::copy_file(scene::testing::project_scene("cornell-box.obj"), o.scene);
  std::filesystem::copy_file(scene::testing::project_scene("cornell-box.mtl"), dir / "scene" / "cornell-box.mtl");
  Baker baker;
  baker.bake(o);
  const double before = radiosity_of(o.out)[0].x;

  // The floor's and walls' white a little darker: materials only.
  std::ifstream in(dir / "scene" / "cornell-box.mtl");
  std::string mtl((std::istreambuf_iterator<char>(in)), {});
  in.close();
  std::size_t changed = 0;
  for (std::size_t at = mtl.find("Kd 0.725"); at != std::string::npos; at = mtl.find("Kd 0.725", at + 1), ++changed)
    mtl.replace(at, 8, "Kd 0.525");
  ASSERT_GT(changed, 0u);
  scene::testing::write_file(dir / "scene", "cornell-box.mtl", mtl);
  const BakeResult m = baker.bake(o);
  EXPECT_EQ(m.report.stages.ran(),
            (std::vector<std::string>{"load", "mesh", "elements", "capacity", "quantise", "solve", "gather", "display"}));
  EXPECT_EQ(m.report.sections.get<ElementsReport>("elements").rows_cache, "hit");
  EXPECT_NE(radiosity_of(o.out)[0].x, before);

  o.camera = "278,273,-800,278,273,0,0,1,0,39";
  const BakeResult v = baker.bake(o);
  EXPECT_EQ(v.report.stages.ran(), (std::vector<std::string>{"load", "mesh", "elements", "display"}));
  EXPECT_EQ(v.report.sections.get<ElementsReport>("elements").elements,
            m.report.sections.get<ElementsReport>("elements").elements);
}

}  // namespace
}  // namespace radbake::bake
