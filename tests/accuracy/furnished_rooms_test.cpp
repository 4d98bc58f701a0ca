// The furnished rooms (scenes/make_rooms.py) against their references (scenes/*.reference.json,
// scripts/room-reference: the same geometry cut along every contact into graded cells, solved in
// double precision). What holds, measured (README, "Accuracy on furnished rooms";
// docs/bench/furnished-rooms.md, whose figures are with per-surface sizing asked for): since the
// mesher splits surfaces along contacts (scene/contact_lines.h; per-surface sizing is off by
// default), every surface of both rooms at high (scripts/room-accuracy) is within 0.5 % but for the
// shelf (its underside 3.2 %, its ends 1.4 % and 2.4 %, its top 1.0 %, where the reference itself
// moved up to 2.5 % from K to 2K), the cabinet's dark end (1.5 %) and four table-leg sides (up to
// 2.0 %). Every surface is bounded here by its measured error rounded up to the
// next tenth of a percent. The bake is deterministic (integer solver; visibility samples seeded by
// the pair; threads never change the numbers), so the rounding is the only margin, kept for the
// one thing that may differ on another machine: Embree's ray tests on another instruction set
// deciding a grazing ray or two. A bound that fails means that surface got worse.
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "bake/baker.h"
#include "bench/surface_means.h"
#include "scene/load_scene.h"
#include "test_support.h"

namespace radbake::bench {
namespace {

namespace fs = std::filesystem;

struct Bound {
  std::string surface;
  double max_error;  // relative, the worst channel
};

struct Room {
  std::string name;  // scenes/<name>.obj, scenes/<name>.reference.json
  std::vector<Bound> high;
};

std::ostream& operator<<(std::ostream& out, const Room& r) { return out << r.name; }

class FurnishedRoom : public ::testing::TestWithParam<Room> {};

// Every solved surface of the scene has a reference of the same area: the reference was made
// from this geometry (scenes/make_rooms.py writes both), so regenerating one without the other fails here.
TEST_P(FurnishedRoom, ReferenceHoldsEverySurfaceWithItsArea) {
  const Room& room = GetParam();
  const RoomReference ref = read_room_reference(scene::testing::project_scene(room.name + ".reference.json"));
  const scene::Scene s = scene::load_scene(scene::testing::project_scene(room.name + ".obj")).scene;
  ASSERT_EQ(ref.levels.size(), 2u);
  EXPECT_EQ(ref.levels[1], 2 * ref.levels[0]);
  std::size_t solved = 0;
  for (const scene::Surface& surface : s.surfaces) {
    if (s.materials[static_cast<std::size_t>(surface.material)].occluder_only()) continue;
    ++solved;
    const auto it = ref.finest().find(surface.name);
    ASSERT_NE(it, ref.finest().end()) << surface.name;
    EXPECT_NEAR(it->second.area, surface.area, 1e-9 * surface.area) << surface.name;
    EXPECT_GT(it->second.elements, ref.means[0].at(surface.name).elements) << surface.name << ": 2K is no finer than K";
  }
  EXPECT_EQ(ref.finest().size(), solved);
}

TEST_P(FurnishedRoom, HighIsWithinTodaysErrorOfTheReference) {
  const Room& room = GetParam();
  const fs::path dir = scene::testing::fresh_temp_dir();
  const fs::path scene_file = scene::testing::project_scene(room.name + ".obj");
  bake::BakeOptions o;
  o.scene = scene_file;
  o.out = dir / "out";
  o.cache_dir = dir / "cache";
  o.quality = bake::Quality::high;
  bake::Baker().bake(o);
  const SurfaceMeans baked = surface_means(read_patch_field(o.out / "patches.csv"),
                                           surface_names(scene::load_scene(scene_file).scene));
  const RoomReference ref = read_room_reference(scene::testing::project_scene(room.name + ".reference.json"));
  for (const Bound& b : room.high) {
    const double error = relative_error(baked.at(b.surface).radiosity, ref.finest().at(b.surface).radiosity);
    EXPECT_LE(error, b.max_error) << b.surface;
  }
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, FurnishedRoom,
    ::testing::Values(
        Room{"long-room",
             {{"cabinet_front", 0.002},
              {"cabinet_left", 0.001},
              {"cabinet_right", 0.016},
              {"cabinet_top", 0.001},
              {"ceiling", 0.001},
              {"floor", 0.001},
              {"light_strong", 0.001},
              {"light_weak", 0.001},
              {"shelf_bottom", 0.033},
              {"shelf_front", 0.002},
              {"shelf_left", 0.014},
              {"shelf_right", 0.025},
              {"shelf_top", 0.011},
              {"wall_back", 0.003},
              {"wall_left", 0.001},
              {"wall_right", 0.001}}},
        Room{"dining-room",
             {{"box_back", 0.001},        {"box_left", 0.001},       {"box_top", 0.001},       {"ceiling", 0.001},
              {"floor", 0.001},           {"leg1_back", 0.003},      {"leg1_front", 0.004},    {"leg1_left", 0.004},
              {"leg1_right", 0.005},      {"leg2_back", 0.008},      {"leg2_front", 0.008},    {"leg2_left", 0.005},
              {"leg2_right", 0.003},      {"leg3_back", 0.003},      {"leg3_front", 0.002},    {"leg3_left", 0.021},
              {"leg3_right", 0.019},      {"leg4_back", 0.009},      {"leg4_front", 0.004},    {"leg4_left", 0.013},
              {"leg4_right", 0.004},      {"light", 0.001},          {"rug", 0.002},           {"tabletop_back", 0.002},
              {"tabletop_bottom", 0.003}, {"tabletop_front", 0.004}, {"tabletop_left", 0.003}, {"tabletop_right", 0.004},
              {"tabletop_top", 0.001},    {"wall_east", 0.001},      {"wall_north", 0.001},    {"wall_south", 0.001},
              {"wall_west", 0.001}}}),
    [](const ::testing::TestParamInfo<Room>& p) {
      std::string n = p.param.name;
      for (char& c : n)
        if (c == '-') c = '_';
      return n;
    });

}  // namespace
}  // namespace radbake::bench
