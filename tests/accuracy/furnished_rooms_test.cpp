// The furnished rooms (scenes/make_rooms.py) against their references (scenes/*.reference.json,
// scripts/room-reference: the same geometry cut along every contact into graded cells, solved in
// double precision). What holds today, measured (README, "Accuracy on furnished rooms"): issue 16's
// targets (1 % at high, 3 % at normal on every surface) do not hold yet; the room's own surfaces
// (walls, floor, rug, ceiling: large, their contacts a small part of them) are within 0.64 % at
// high, and each is bounded here by its measured error rounded up to the next tenth of a percent.
// The bake is deterministic (integer solver; visibility samples seeded by the pair; threads never
// change the numbers), so the rounding is the only margin, kept for the one thing that may differ
// on another machine: Embree's ray tests on another instruction set deciding a grazing ray or two.
// A bound that fails means that surface got worse. The furniture's errors (up to 14 %, the
// README's table) are not asserted: they are what issue 16's meshing is to change.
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
             {{"floor", 0.001}, {"ceiling", 0.006}, {"wall_back", 0.003}, {"wall_left", 0.001}, {"wall_right", 0.004}}},
        Room{"dining-room",
             {{"floor", 0.004},
              {"rug", 0.005},
              {"ceiling", 0.007},
              {"wall_north", 0.005},
              {"wall_south", 0.005},
              {"wall_west", 0.004},
              {"wall_east", 0.005}}}),
    [](const ::testing::TestParamInfo<Room>& p) {
      std::string n = p.param.name;
      for (char& c : n)
        if (c == '-') c = '_';
      return n;
    });

}  // namespace
}  // namespace radbake::bench
