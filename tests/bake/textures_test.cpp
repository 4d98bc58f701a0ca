// Textures in the bake (issue 17): a floor whose texture is half red, half blue between two white
// walls under a white light; the wall beside the red half gets more red than blue (the bleed), the
// other more blue; report.json lists the textured material; a changed texture re-solves with the
// cached form factors; a missing texture is a scene warning and the bake goes on. And an output
// folder inside the scene's folder: fine unless replacing it would delete an input.
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "bake/baker.h"
#include "bake_folder.h"
#include "test_support.h"
#include "texture_files.h"

namespace radbake::bake {
namespace {

using scene::testing::fresh_temp_dir;
using scene::testing::kBlue;
using scene::testing::kRed;
using scene::testing::linear;
using testing::read_json;

// The floor (u = x / 4: red for x < 2, blue beyond) between a west wall (x = 0) and an east wall
// (x = 4), under a ceiling that emits white: an open 4 × 4 × 4 room.
constexpr const char* kRoom =
    "o west_wall\nusemtl white\nv 0 0 0\nv 0 4 0\nv 0 4 4\nv 0 0 4\nf 5 6 7 8\n"
    "o east_wall\nusemtl white\nv 4 0 4\nv 4 4 4\nv 4 4 0\nv 4 0 0\nf 9 10 11 12\n"
    "o light\nusemtl light\nv 0 4 0\nv 4 4 0\nv 4 4 4\nv 0 4 4\nf 13 14 15 16\n";
constexpr const char* kRoomMaterials = "newmtl white\nKd 0.8 0.8 0.8\nnewmtl light\nKd 0 0 0\nKe 1 1 1\n";

std::filesystem::path write_room(const std::filesystem::path& dir, const std::string& texture = "floor.png") {
  std::filesystem::create_directories(dir);
  return scene::testing::write_floor_obj(dir, {.texture = texture}, kRoom, kRoomMaterials);
}

BakeOptions room_bake(const std::filesystem::path& scene, const std::filesystem::path& out, const std::filesystem::path& cache) {
  BakeOptions o;
  o.scene = scene;
  o.out = out;
  o.cache_dir = cache;
  o.patch_size = 1;
  o.ff_samples = 4;
  return o;
}

// Area-weighted mean radiosity per surface name, from patches.csv.
std::map<std::string, glm::dvec3> radiosity_by_surface(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  std::map<std::string, glm::dvec3> sum;
  std::map<std::string, double> area;
  while (std::getline(in, line)) {
    std::vector<double> cells;
    std::stringstream s(line.substr(0, line.find('"')));
    for (std::string cell; std::getline(s, cell, ',');) cells.push_back(std::stod(cell));
    const std::string name = line.substr(line.find('"') + 1, line.rfind('"') - line.find('"') - 1);
    sum[name] += cells.at(2) * glm::dvec3(cells.at(15), cells.at(16), cells.at(17));
    area[name] += cells.at(2);
  }
  for (auto& [name, s] : sum) s /= area[name];
  return sum;
}

TEST(BakeTextures, TheRedHalfOfTheFloorBleedsRedOntoTheWallBesideIt) {
  const auto dir = fresh_temp_dir();
  scene::testing::write_halves_png(dir / "room" / "floor.png", 4, 2, kRed, kBlue);
  const BakeOptions o = room_bake(write_room(dir / "room"), dir / "out", dir / "cache");
  const BakeResult r = Baker().bake(o);
  EXPECT_EQ(r.report.scene.channels, 3);
  const auto b = radiosity_by_surface(o.out / "patches.csv");
  const glm::dvec3 west = b.at("west_wall"), east = b.at("east_wall");
  EXPECT_GT(west.x, west.z) << "the wall beside the red half";
  EXPECT_GT(east.z, east.x) << "the wall beside the blue half";
  EXPECT_GT(west.x, east.x);
  EXPECT_GT(east.z, west.z);

  const nlohmann::json textures = read_json(o.out / "report.json").at("scene").at("textures");
  ASSERT_EQ(textures.size(), 1u) << textures.dump(2);
  EXPECT_EQ(textures[0].at("material"), "rug");
  EXPECT_EQ(textures[0].at("texture"), (dir / "room" / "floor.png").string());
  EXPECT_EQ(textures[0].at("width"), 4);
  EXPECT_EQ(textures[0].at("height"), 2);
  EXPECT_EQ(textures[0].at("patches"), 16);
  EXPECT_EQ(textures[0].at("patches_at_ceiling"), 0);
  // The floor maps the texture once: its patches' mean is the factor times the texture's mean.
  const glm::dvec3 mean = glm::dvec3(0.9, 0.8, 0.7) * 0.5 * (linear(kRed) + linear(kBlue));
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(textures[0].at("mean_reflectance")[static_cast<std::size_t>(c)].get<double>(), mean[c], 1e-12) << c;
    EXPECT_NEAR(textures[0].at("texel_mean")[static_cast<std::size_t>(c)].get<double>(),
                0.5 * (linear(kRed)[c] + linear(kBlue)[c]), 1e-15)
        << c;
  }
}

// A texture's contents are a material input: new texels re-solve, the form factors from the cache.
TEST(BakeTextures, AChangedTextureSolvesAgainWithTheCachedFormFactors) {
  const auto dir = fresh_temp_dir();
  scene::testing::write_halves_png(dir / "room" / "floor.png", 4, 2, kRed, kBlue);
  const BakeOptions o = room_bake(write_room(dir / "room"), dir / "out", dir / "cache");
  const BakeResult first = Baker().bake(o);
  EXPECT_GT(radiosity_by_surface(o.out / "patches.csv").at("west_wall").x,
            radiosity_by_surface(o.out / "patches.csv").at("west_wall").z);
  const BakeResult same = Baker().bake(o);  // the same texels: nothing to solve
  EXPECT_EQ(same.report.stages.ran(), (std::vector<std::string>{"load", "mesh", "display"}));

  scene::testing::write_halves_png(dir / "room" / "floor.png", 4, 2, kBlue, kRed);  // the halves swapped
  const BakeResult second = Baker().bake(o);
  EXPECT_EQ(second.report.stages.ran(), (std::vector<std::string>{"load", "mesh", "capacity", "quantise", "solve", "display"}));
  EXPECT_EQ(second.report.form_factors.cache, CacheOutcome::hit);
  EXPECT_EQ(second.report.form_factors.key, first.report.form_factors.key);
  const glm::dvec3 west = radiosity_by_surface(o.out / "patches.csv").at("west_wall");
  EXPECT_GT(west.z, west.x) << "the west wall now stands beside the blue half";
}

TEST(BakeTextures, AMissingTextureIsASceneWarningAndTheBakeGoesOn) {
  const auto dir = fresh_temp_dir();
  const BakeOptions o = room_bake(write_room(dir / "room", "missing.png"), dir / "out", dir / "cache");
  const BakeResult r = Baker().bake(o);
  const nlohmann::json scene = read_json(o.out / "report.json").at("scene");
  std::string found;
  for (const std::string w : scene.at("warnings"))
    if (w.find("texture 'missing.png' cannot be read") != std::string::npos) found = w;
  EXPECT_EQ(found, (dir / "room" / "floor.mtl").string() + ":1: warning: material 'rug': texture 'missing.png' cannot be " +
                       "read: no such file (" + (dir / "room" / "missing.png").string() +
                       "); its reflectance falls back to Kd 0.9 0.8 0.7")
      << scene.at("warnings").dump(2);
  EXPECT_FALSE(scene.contains("textures"));  // nothing was textured
  EXPECT_EQ(r.report.scene.channels, 3);     // Kd 0.9 0.8 0.7 is not grey
}

// --out inside the scene's folder, holding none of its files: baked (and baked again).
TEST(BakeOutput, AFolderInsideTheScenesFolderThatHoldsNoInputBakes) {
  const auto dir = fresh_temp_dir();
  scene::testing::write_halves_png(dir / "room" / "floor.png", 4, 2, kRed, kBlue);
  const BakeOptions o = room_bake(write_room(dir / "room"), dir / "room" / "bake", dir / "cache");
  Baker().bake(o);
  Baker().bake(o);
  EXPECT_TRUE(std::filesystem::is_regular_file(o.out / "report.json"));
  EXPECT_TRUE(std::filesystem::is_regular_file(dir / "room" / "floor.obj"));
}

// --out the scene's own folder, or the folder its texture is in: replacing it would delete an
// input, so the bake refuses before it computes or writes anything (no form-factor cache either).
TEST(BakeOutput, AFolderWhoseReplacementWouldDeleteAnInputIsRefusedFirst) {
  const auto dir = fresh_temp_dir();
  std::filesystem::create_directories(dir / "room" / "textures");
  scene::testing::write_halves_png(dir / "room" / "textures" / "floor.png", 4, 2, kRed, kBlue);
  const std::filesystem::path scene = write_room(dir / "room", "textures/floor.png");
  const auto refusal = [&](const std::filesystem::path& out) {
    try {
      Baker().bake(room_bake(scene, out, dir / "cache"));
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("baked");
  };
  EXPECT_EQ(refusal(dir / "room"), "--out " + (dir / "room").string() + " would replace the folder " + (dir / "room").string() +
                                       " as a whole, deleting " + scene.string() +
                                       " (the scene file), an input of this bake: choose an output folder that holds "
                                       "no input (a new folder inside the scene's folder is fine)");
  const std::string texture = refusal(dir / "room" / "textures");
  EXPECT_NE(texture.find("deleting " + (dir / "room" / "textures" / "floor.png").string() + " (texture of material 'rug')"),
            std::string::npos)
      << texture;
  const std::string parent = refusal(dir);  // a folder above the scene's
  EXPECT_NE(parent.find("deleting " + scene.string() + " (the scene file)"), std::string::npos) << parent;
  EXPECT_FALSE(std::filesystem::exists(dir / "cache"));  // no form factors were computed
  EXPECT_TRUE(std::filesystem::is_regular_file(scene));
  EXPECT_TRUE(std::filesystem::is_regular_file(dir / "room" / "floor.mtl"));
  EXPECT_TRUE(std::filesystem::is_regular_file(dir / "room" / "textures" / "floor.png"));
  for (const auto& e : std::filesystem::directory_iterator(dir))  // no lock or staging folder beside any of them
    EXPECT_EQ(e.path().filename().string().rfind(".", 0), std::string::npos) << e.path();
}

}  // namespace
}  // namespace radbake::bake
