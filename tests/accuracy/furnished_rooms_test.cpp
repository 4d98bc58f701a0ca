// The furnished rooms (scenes/make_rooms.py) against their references (scenes/*.reference.json,
// scripts/room-reference: the same geometry cut along every contact into graded cells, solved in
// double precision). What holds, measured (README, "Accuracy on furnished rooms";
// docs/bench/furnished-rooms.md): with the mesher's splits along contacts, the graded row beside
// each standing contact (scene/contact_lines.h, graded_lines) and patch sizes from the mesh scale
// (Scene::mesh_scale), every surface of both rooms is within 1 % of its reference at high and 3 %
// at normal (issue 16's targets), and the surfaces' RMS error falls from draft to normal to high.
// At high every surface is also bounded by its measured error rounded up to the next tenth of a
// percent (worst: the shelf's end 0.72 %, its underside 0.56 %, a table leg 0.45 %). The bake is
// deterministic (integer solver; visibility samples seeded by the pair; threads never change the
// numbers), so the rounding is the only margin, kept for the one thing that may differ on another
// machine: Embree's ray tests on another instruction set deciding a grazing ray or two. A bound
// that fails means that surface got worse.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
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

// Each surface's relative error (the worst channel) against the room's reference, of its bake at `quality`.
std::map<std::string, double> errors_at(const std::string& room, bake::Quality quality) {
  const fs::path dir = scene::testing::fresh_temp_dir();
  const fs::path scene_file = scene::testing::project_scene(room + ".obj");
  bake::BakeOptions o;
  o.scene = scene_file;
  o.out = dir / "out";
  o.cache_dir = dir / "cache";
  o.quality = quality;
  bake::Baker().bake(o);
  const SurfaceMeans means = surface_means(read_patch_field(o.out / "patches.csv"),
                                           surface_names(scene::load_scene(scene_file).scene));
  fs::remove_all(dir);
  const RoomReference ref = read_room_reference(scene::testing::project_scene(room + ".reference.json"));
  std::map<std::string, double> errors;
  for (const auto& [name, reference] : ref.finest()) errors[name] = relative_error(means.at(name).radiosity, reference.radiosity);
  return errors;
}

double rms_of(const std::map<std::string, double>& errors) {
  double sum = 0.0;
  for (const auto& [name, e] : errors) sum += e * e;
  return std::sqrt(sum / static_cast<double>(errors.size()));
}

double worst_of(const std::map<std::string, double>& errors) {
  double worst = 0.0;
  for (const auto& [name, e] : errors) worst = std::max(worst, e);
  return worst;
}

// One test for all three presets, so that each is baked once (a bake of the dining room at high
// is 13 s in release, several times that under the sanitizers).
TEST_P(FurnishedRoom, PresetsHoldTheirTargetsInOrderAndHighItsMeasuredError) {
  const Room& room = GetParam();
  const std::map<std::string, double> draft = errors_at(room.name, bake::Quality::draft);
  const std::map<std::string, double> normal = errors_at(room.name, bake::Quality::normal);
  const std::map<std::string, double> high = errors_at(room.name, bake::Quality::high);
  // Issue 16's targets: every surface within 3 % of the reference at normal and 1 % at high.
  for (const auto& [name, e] : normal) EXPECT_LE(e, 0.03) << name << " at normal";
  for (const auto& [name, e] : high) EXPECT_LE(e, 0.01) << name << " at high";
  // The presets are ordered: the surfaces' RMS error falls from draft to normal to high, and the
  // worst surface at high is better than at draft. (On the dining room the worst surfaces at normal
  // and high are within the reference's own K→2K change of each other: 0.41 % and 0.45 %.)
  EXPECT_GT(rms_of(draft), rms_of(normal));
  EXPECT_GT(rms_of(normal), rms_of(high));
  EXPECT_GT(worst_of(draft), worst_of(high));
  // Today's high, surface by surface.
  ASSERT_EQ(high.size(), room.high.size());
  for (const Bound& b : room.high) EXPECT_LE(high.at(b.surface), b.max_error) << b.surface << " at high";
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, FurnishedRoom,
    ::testing::Values(
        Room{"long-room",
             {{"cabinet_front", 0.001},
              {"cabinet_left", 0.001},
              {"cabinet_right", 0.002},
              {"cabinet_top", 0.001},
              {"ceiling", 0.001},
              {"floor", 0.001},
              {"light_strong", 0.001},
              {"light_weak", 0.001},
              {"shelf_bottom", 0.006},
              {"shelf_front", 0.001},
              {"shelf_left", 0.005},
              {"shelf_right", 0.008},
              {"shelf_top", 0.002},
              {"wall_back", 0.001},
              {"wall_left", 0.001},
              {"wall_right", 0.001}}},
        Room{"dining-room",
             {{"box_back", 0.001},        {"box_left", 0.001},       {"box_top", 0.001},       {"ceiling", 0.001},
              {"floor", 0.001},           {"leg1_back", 0.003},      {"leg1_front", 0.001},    {"leg1_left", 0.001},
              {"leg1_right", 0.001},      {"leg2_back", 0.003},      {"leg2_front", 0.004},    {"leg2_left", 0.002},
              {"leg2_right", 0.002},      {"leg3_back", 0.001},      {"leg3_front", 0.001},    {"leg3_left", 0.004},
              {"leg3_right", 0.001},      {"leg4_back", 0.002},      {"leg4_front", 0.002},    {"leg4_left", 0.005},
              {"leg4_right", 0.002},      {"light", 0.001},          {"rug", 0.001},           {"tabletop_back", 0.001},
              {"tabletop_bottom", 0.002}, {"tabletop_front", 0.001}, {"tabletop_left", 0.001}, {"tabletop_right", 0.001},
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
