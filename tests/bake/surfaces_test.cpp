// Surfaces by name (issue 17): a scene file written here with named objects and groups (OBJ) or
// nodes and meshes (glTF), baked on the emulator; patches.csv names each patch's surface and
// report.json lists every surface with its material, area, patches, culled patches and whether
// it was dropped.
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "bake/baker.h"
#include "bake_folder.h"
#include "test_support.h"

namespace radbake::bake {
namespace {

using scene::testing::fresh_temp_dir;
using scene::testing::write_file;
using testing::read_json;

// patches.csv's rows by their last column (the quoted surface name): the patches, the surface
// index they give and their total area.
struct Rows {
  int patches = 0;
  std::string surface_index;
  double area = 0;
};
std::map<std::string, Rows> rows_by_name(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.substr(line.rfind(',') + 1), "surface_name");
  std::map<std::string, Rows> out;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream s(line.substr(0, line.find('"')));  // the numbers, before the name
    for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
    EXPECT_EQ(cells.size(), 18u) << line;
    Rows& r = out[line.substr(line.find('"'))];
    ++r.patches;
    r.surface_index = cells.at(1);
    r.area += std::stod(cells.at(2));
  }
  return out;
}

BakeOptions bake_of(const std::filesystem::path& scene, const std::filesystem::path& dir, double patch_size) {
  BakeOptions o;
  o.scene = scene;
  o.out = dir / "out";
  o.cache_dir = dir / "cache";
  o.patch_size = patch_size;
  o.ff_samples = 4;
  return o;
}

// A 2×2 floor (object), a 1×1 lamp above it (group), a black card that only blocks light and a
// 2×2 underside below the floor facing away from everything (culled).
const char* kObj = R"(mtllib named.mtl
v 0 0 0
v 0 0 2
v 2 0 2
v 2 0 0
v 0.5 1 0.5
v 1.5 1 0.5
v 1.5 1 1.5
v 0.5 1 1.5
v 3 0 0
v 3 0 1
v 3 1 1
v 3 1 0
v 0 -1 0
v 2 -1 0
v 2 -1 2
v 0 -1 2
o floor
usemtl grey
f 1 2 3 4
g lamp
usemtl light
f 5 6 7 8
o card
usemtl black
f 9 10 11 12
o underside
usemtl grey
f 13 14 15 16
)";
const char* kMtl = R"(newmtl grey
Kd 0.5 0.5 0.5
newmtl light
Kd 0.5 0.5 0.5
Ke 5 5 5
newmtl black
Kd 0 0 0
)";

TEST(BakeSurfaces, ObjObjectsAndGroupsAreNamedInThePatchTableAndTheReport) {
  const auto dir = fresh_temp_dir();
  write_file(dir, "named.mtl", kMtl);
  const BakeOptions o = bake_of(write_file(dir, "named.obj", kObj), dir, 0.5);
  Baker().bake(o);

  const nlohmann::json surfaces = read_json(o.out / "report.json").at("surfaces");
  ASSERT_EQ(surfaces.size(), 4u) << surfaces.dump(1);
  const auto expect = [&](int i, const char* name, const char* material, double area, int elements, int culled, bool dropped) {
    const nlohmann::json& s = surfaces.at(static_cast<std::size_t>(i));
    EXPECT_EQ(s.at("index"), i);
    EXPECT_EQ(s.at("name"), name);
    EXPECT_EQ(s.at("material"), material) << name;
    EXPECT_DOUBLE_EQ(s.at("area").get<double>(), area) << name;
    EXPECT_EQ(s.at("elements"), elements) << name;
    EXPECT_EQ(s.at("culled"), culled) << name;
    EXPECT_EQ(s.at("dropped"), dropped) << name;
  };
  expect(0, "floor", "grey", 4, 16, 0, false);  // 2 × 2 at 0.5: 16 patches
  expect(1, "lamp", "light", 1, 4, 0, false);
  expect(2, "card", "black", 1, 0, 0, true);         // black, not emitting: an occluder, not solved
  expect(3, "underside", "grey", 4, 16, 16, false);  // faces away from everything: all culled

  const std::map<std::string, Rows> rows = rows_by_name(o.out / "patches.csv");
  ASSERT_EQ(rows.size(), 3u);  // the card has no patch
  EXPECT_EQ(rows.at("\"floor\"").patches, 16);
  EXPECT_EQ(rows.at("\"floor\"").surface_index, "0");
  EXPECT_DOUBLE_EQ(rows.at("\"floor\"").area, 4);
  EXPECT_EQ(rows.at("\"lamp\"").patches, 4);
  EXPECT_EQ(rows.at("\"lamp\"").surface_index, "1");
  EXPECT_DOUBLE_EQ(rows.at("\"lamp\"").area, 1);
  EXPECT_EQ(rows.at("\"underside\"").surface_index, "3");

  // Baked again unchanged, the solve is reused and with it the cull's counts.
  Baker().bake(o);
  const nlohmann::json again = read_json(o.out / "report.json");
  EXPECT_EQ(again.at("stages_reused"), nlohmann::json::array({"capacity", "form_factors", "quantise", "solve"}));
  EXPECT_EQ(again.at("surfaces"), surfaces);
}

// Node names, a mesh's name where its node has none, and a name with a comma and quotes (quoted
// in patches.csv as RFC 4180 says).
TEST(BakeSurfaces, GltfNodesAndMeshesAreNamed) {
  const auto dir = fresh_temp_dir();
  const std::string gltf = R"({
  "asset": {"version": "2.0"},
  "scene": 0,
  "scenes": [{"nodes": [0, 1]}],
  "nodes": [{"name": "floor, \"main\"", "mesh": 0}, {"mesh": 1}],
  "materials": [
    {"name": "grey", "pbrMetallicRoughness": {"baseColorFactor": [0.5, 0.5, 0.5, 1.0]}},
    {"name": "glow", "pbrMetallicRoughness": {"baseColorFactor": [0.5, 0.5, 0.5, 1.0]}, "emissiveFactor": [1, 1, 1]}
  ],
  "meshes": [
    {"name": "floor_mesh", "primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "material": 0}]},
    {"name": "lamp_mesh", "primitives": [{"attributes": {"POSITION": 0}, "indices": 2, "material": 1}]}
  ],
  "buffers": [{"byteLength": 120, "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAAAAAAAAAAAAAIA/AACAPwAAAAAAAIA/AACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAACAPwAAgD8AAAAAAACAPwAAgD8AAIA/AAAAAAAAgD8AAIA/AAABAAIAAAACAAMABAAFAAYABAAGAAcA"}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 96}, {"buffer": 0, "byteOffset": 96, "byteLength": 24}],
  "accessors": [
    {"bufferView": 0, "componentType": 5126, "count": 8, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 1]},
    {"bufferView": 1, "byteOffset": 0, "componentType": 5123, "count": 6, "type": "SCALAR"},
    {"bufferView": 1, "byteOffset": 12, "componentType": 5123, "count": 6, "type": "SCALAR"}
  ]
})";
  const BakeOptions o = bake_of(write_file(dir, "named.gltf", gltf), dir, 0.25);
  Baker().bake(o);

  const nlohmann::json surfaces = read_json(o.out / "report.json").at("surfaces");
  ASSERT_EQ(surfaces.size(), 2u) << surfaces.dump(1);
  EXPECT_EQ(surfaces[0].at("name"), "floor, \"main\"");
  EXPECT_EQ(surfaces[0].at("material"), "grey");
  EXPECT_EQ(surfaces[1].at("name"), "lamp_mesh");
  EXPECT_EQ(surfaces[1].at("material"), "glow");
  const std::map<std::string, Rows> rows = rows_by_name(o.out / "patches.csv");
  ASSERT_EQ(rows.size(), 2u);
  const Rows& floor = rows.at("\"floor, \"\"main\"\"\"");
  const Rows& lamp = rows.at("\"lamp_mesh\"");
  for (std::size_t i = 0; i < 2; ++i) {
    const Rows& r = i == 0 ? floor : lamp;
    EXPECT_DOUBLE_EQ(surfaces[i].at("area").get<double>(), 1);  // unit squares
    EXPECT_NEAR(r.area, 1, 1e-9);
    EXPECT_EQ(surfaces[i].at("elements"), r.patches);
    EXPECT_EQ(r.surface_index, std::to_string(i));
    EXPECT_GE(r.patches, 16);  // 1 × 1 at 0.25: at least 4 × 4
  }
}

}  // namespace
}  // namespace radbake::bake
