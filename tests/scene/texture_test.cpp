// Albedo textures (issue 17): a floor whose texture is half red, half blue, as an OBJ (map_Kd) and
// a glTF (baseColorTexture on TEXCOORD_1), meshed into 1 × 1 patches. A patch's reflectance is the
// factor times the mean of the texels it covers, sRGB decoded: on the red half exactly the factor ×
// red, on the blue half × blue, across the boundary the area-weighted mean (coverage is exact, so the
// values are asserted to rounding). A missing or undecodable texture warns and falls back.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include "scene/load_scene.h"
#include "scene/mesher.h"
#include "scene/texel_coverage.h"
#include "scene/texture.h"
#include "test_support.h"
#include "texture_files.h"

namespace radbake::scene {
namespace {

using testing::find;
using testing::fresh_temp_dir;
using testing::kBlue;
using testing::kRed;
using testing::linear;
using testing::listing;

// Rounding of the clip and the barycentric map: a few ulps of values near 1.
constexpr double kRounding = 1e-12;

::testing::AssertionResult near(const glm::dvec3& actual, const glm::dvec3& expected) {
  if (std::abs(actual.x - expected.x) <= kRounding && std::abs(actual.y - expected.y) <= kRounding &&
      std::abs(actual.z - expected.z) <= kRounding)
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "(" << actual.x << ", " << actual.y << ", " << actual.z << ") is not (" << expected.x
                                       << ", " << expected.y << ", " << expected.z << ")";
}

Texture halves(int width, int height, Wrap wrap = Wrap::repeat) {
  Texture t;
  t.width = width;
  t.height = height;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const auto& c = 2 * x < width ? kRed : kBlue;
      t.srgb.insert(t.srgb.end(), c.begin(), c.end());
    }
  t.wrap_u = t.wrap_v = wrap;
  return t;
}

glm::dvec3 mean_over(const Texture& t, const std::vector<glm::dvec2>& uv) {
  const TexelIntegral i = integrate_texels(t, uv);
  return i.sum / i.area;
}

TEST(Texture, DecodesSrgbByTheStandard) {
  for (int v : {0, 5, 10, 11, 128, 200, 255})
    EXPECT_DOUBLE_EQ(srgb_to_linear(static_cast<std::uint8_t>(v)), testing::srgb_decoded(static_cast<std::uint8_t>(v))) << v;
  EXPECT_EQ(srgb_to_linear(255), 1.0);
  EXPECT_NEAR(srgb_to_linear(128), 0.2158605, 1e-7);  // the published value for 128
}

// A header that claims more texels than are decoded is refused before any are allocated.
TEST(Texture, RefusesAHeaderClaimingTooManyTexels) {
  const auto dir = fresh_temp_dir();
  testing::write_halves_png(dir / "small.png", 2, 1, kRed, kBlue);
  std::ifstream in(dir / "small.png", std::ios::binary);
  std::vector<std::uint8_t> png((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(png.size(), 24u);
  const std::uint8_t claim[8] = {0, 0, 0x27, 0x10, 0, 0, 0x27, 0x10};  // IHDR: 10,000 × 10,000
  std::copy(claim, claim + 8, png.begin() + 16);
  std::string error;
  EXPECT_FALSE(decode_texture(png.data(), png.size(), &error));
  EXPECT_EQ(error, "10000 x 10000 texels is more than the 67108864 read");
  std::string fine;
  EXPECT_TRUE(read_texture_file((dir / "small.png").string(), &fine)) << fine;
}

TEST(TexelCoverage, IsExactOverCellsAndPartCells) {
  const Texture t = halves(4, 2);
  // [0, 0.75] × [0, 1]: two thirds red, one third blue, by area.
  EXPECT_TRUE(near(mean_over(t, {{0, 0}, {0.75, 0}, {0.75, 1}, {0, 1}}), (2.0 * linear(kRed) + linear(kBlue)) / 3.0));
  // A triangle with its corner on the boundary: (0.25, 0), (0.75, 0), (0.5, 1) is half each side.
  EXPECT_TRUE(near(mean_over(t, {{0.25, 0}, {0.75, 0}, {0.5, 1}}), 0.5 * (linear(kRed) + linear(kBlue))));
  // Either winding.
  EXPECT_TRUE(near(mean_over(t, {{0.5, 1}, {0.75, 0}, {0.25, 0}}), 0.5 * (linear(kRed) + linear(kBlue))));
}

TEST(TexelCoverage, WrapModesReadOutsideTheImage) {
  const std::vector<glm::dvec2> past_the_edge{{1.0, 0}, {1.4, 0}, {1.4, 1}, {1.0, 1}};     // u in [1, 1.4]
  EXPECT_TRUE(near(mean_over(halves(4, 2, Wrap::repeat), past_the_edge), linear(kRed)));   // the left half again
  EXPECT_TRUE(near(mean_over(halves(4, 2, Wrap::clamp), past_the_edge), linear(kBlue)));   // the last column
  EXPECT_TRUE(near(mean_over(halves(4, 2, Wrap::mirror), past_the_edge), linear(kBlue)));  // the right half, mirrored
  const std::vector<glm::dvec2> before{{-0.4, 0}, {0, 0}, {0, 1}, {-0.4, 1}};
  EXPECT_TRUE(near(mean_over(halves(4, 2, Wrap::repeat), before), linear(kBlue)));
  EXPECT_TRUE(near(mean_over(halves(4, 2, Wrap::clamp), before), linear(kRed)));
  EXPECT_TRUE(near(mean_over(halves(4, 2, Wrap::mirror), before), linear(kRed)));
}

// Over the budget (a 64 × 64 texture tiled 256 × 256 times under one polygon: 2.7 × 10^8 cells), the
// cells grow to k × k texels, k = 16,384 / 512 = 32, each read at its centre: here each coarse cell
// is exactly one half of a period (red or blue), so the estimate is exact too, and 512 × 512 cells
// were visited, not 2.7 × 10^8.
TEST(TexelCoverage, OverTheBudgetItReadsCoarseCellsAtTheirCentres) {
  const glm::dvec3 got = mean_over(halves(64, 64), {{0, 0}, {256, 0}, {256, 256}, {0, 256}});
  EXPECT_TRUE(near(got, 0.5 * (linear(kRed) + linear(kBlue))));
}

// The patches of the 4 × 4 floor, by the x of their centroid.
std::vector<const Patch*> row_at_z(const PatchMesh& mesh, double z) {
  std::vector<const Patch*> row;
  for (const Patch& p : mesh.patches)
    if (std::abs(p.centroid.z - z) < 1e-9) row.push_back(&p);
  std::sort(row.begin(), row.end(), [](const Patch* a, const Patch* b) { return a->centroid.x < b->centroid.x; });
  return row;
}

// u = (x + 0.75) / 4 (0.1875 to 1.1875, exact in float too): the boundary (u = 0.5) at x = 1.25,
// the wrap (u = 1) at x = 3.25. Patches [0, 1] red; [1, 2] a quarter red, three quarters blue;
// [2, 3] blue; [3, 4] a quarter blue, then red again (the texture repeats).
const testing::FloorMapping kMapping{.u_offset = 0.75, .u_span = 4.0};

void expect_floor_patches(const LoadResult& loaded, const glm::dvec3& factor) {
  const PatchMesh mesh = mesh_scene(loaded.scene, {1.0});
  ASSERT_EQ(mesh.patches.size(), 16u);
  EXPECT_FALSE(mesh.grey);
  for (double z : {0.5, 1.5, 2.5, 3.5}) {
    const auto row = row_at_z(mesh, z);
    ASSERT_EQ(row.size(), 4u);
    for (const Patch* p : row) ASSERT_TRUE(p->textured_reflectance);
    EXPECT_TRUE(near(*row[0]->textured_reflectance, factor * linear(kRed)));
    EXPECT_TRUE(near(*row[1]->textured_reflectance, factor * (0.25 * linear(kRed) + 0.75 * linear(kBlue))));
    EXPECT_TRUE(near(*row[2]->textured_reflectance, factor * linear(kBlue)));
    EXPECT_TRUE(near(*row[3]->textured_reflectance, factor * (0.25 * linear(kBlue) + 0.75 * linear(kRed))));
  }
}

TEST(Textures, AnObjFloorReadsItsMapKdPerPatch) {
  const auto dir = fresh_temp_dir();
  testing::write_halves_png(dir / "floor.png", 4, 2, kRed, kBlue);
  const LoadResult loaded = load_scene(testing::write_floor_obj(dir, kMapping));
  ASSERT_EQ(loaded.scene.textures.size(), 1u) << listing(loaded.warnings);
  EXPECT_EQ(loaded.scene.textures[0].path, (dir / "floor.png").string());
  EXPECT_EQ(loaded.scene.materials.at(0).texture, 0);
  expect_floor_patches(loaded, {0.9, 0.8, 0.7});
}

TEST(Textures, AGltfFloorReadsItsBaseColorTextureOnItsCoordinateSet) {
  const auto dir = fresh_temp_dir();
  testing::write_halves_png(dir / "floor.png", 4, 2, kRed, kBlue);
  const LoadResult loaded = load_scene(testing::write_floor_gltf(dir, kMapping));
  ASSERT_EQ(loaded.scene.textures.size(), 1u) << listing(loaded.warnings);
  // TEXCOORD_0 would read red everywhere: set 1 is the one the material names.
  expect_floor_patches(loaded, {0.9, 0.8, 0.7});
  std::vector<std::string> inputs;
  for (const InputFile& f : loaded.scene.inputs) inputs.push_back(f.role + ": " + f.path);
  EXPECT_EQ(inputs, (std::vector<std::string>{"the scene file: " + (dir / "floor.gltf").string(),
                                              "buffers[0]: " + (dir / "floor.bin").string(),
                                              "texture of material 'rug': " + (dir / "floor.png").string()}));
}

// The image embedded in the .bin through a buffer view (as a .glb holds it) reads the same.
TEST(Textures, AGltfImageInABufferViewReadsTheSame) {
  const auto dir = fresh_temp_dir();
  testing::write_halves_png(dir / "floor.png", 4, 2, kRed, kBlue);
  testing::FloorMapping embedded = kMapping;
  embedded.embed = true;
  const std::filesystem::path file = testing::write_floor_gltf(dir, embedded);
  std::filesystem::remove(dir / "floor.png");  // only the copy in the buffer is left
  const LoadResult loaded = load_scene(file);
  ASSERT_EQ(loaded.scene.textures.size(), 1u) << listing(loaded.warnings);
  EXPECT_EQ(loaded.scene.textures[0].path, "images[0]");
  expect_floor_patches(loaded, {0.9, 0.8, 0.7});
}

// A factor × texel above the ceiling is clamped to it, per channel, and only the product: Kd 1 1 1
// beside a map_Kd (as exporters write it) is not clamped first.
TEST(Textures, TheReflectanceCeilingAppliesAfterTexturing) {
  const auto dir = fresh_temp_dir();
  testing::write_halves_png(dir / "floor.png", 4, 2, {255, 255, 255}, kBlue);
  const LoadResult loaded = load_scene(testing::write_floor_obj(dir, {.factor = {1, 1, 1}}));
  const PatchMesh mesh = mesh_scene(loaded.scene, {1.0});
  const auto row = row_at_z(mesh, 0.5);
  ASSERT_EQ(row.size(), 4u);
  EXPECT_EQ(*row[0]->textured_reflectance, glm::dvec3(kReflectanceCeiling));
  EXPECT_TRUE(near(*row[3]->textured_reflectance, glm::min(linear(kBlue), glm::dvec3(kReflectanceCeiling))));
}

TEST(Textures, AMissingTextureWarnsAndFallsBackToKd) {
  const auto dir = fresh_temp_dir();
  const LoadResult loaded = load_scene(testing::write_floor_obj(dir, {.texture = "textures/missing.png"}));
  const auto warned = find(loaded.warnings, Action::warned, "texture 'textures/missing.png' cannot be read");
  ASSERT_EQ(warned.size(), 1u) << listing(loaded.warnings);
  EXPECT_EQ(warned[0].file, (dir / "floor.mtl").string());
  EXPECT_EQ(warned[0].line, 1);
  EXPECT_NE(warned[0].message.find("material 'rug'"), std::string::npos) << warned[0].message;
  EXPECT_NE(warned[0].message.find("no such file (" + (dir / "textures/missing.png").string() + ")"), std::string::npos)
      << warned[0].message;
  EXPECT_NE(warned[0].message.find("falls back to Kd 0.9 0.8 0.7"), std::string::npos) << warned[0].message;
  EXPECT_TRUE(loaded.scene.textures.empty());
  const PatchMesh mesh = mesh_scene(loaded.scene, {1.0});
  for (const Patch& p : mesh.patches) EXPECT_FALSE(p.textured_reflectance);
  EXPECT_TRUE(testing::near_rgb(loaded.scene.materials.at(0).reflectance, {0.9, 0.8, 0.7}));
}

TEST(Textures, AnUndecodableTextureWarnsAndFallsBackToTheFactor) {
  const auto dir = fresh_temp_dir();
  testing::write_file(dir, "floor.png", "not a PNG at all");
  const LoadResult loaded = load_scene(testing::write_floor_gltf(dir, {}));
  const auto warned = find(loaded.warnings, Action::warned, "material 'rug': texture 'floor.png' cannot be read: stb_image");
  ASSERT_EQ(warned.size(), 1u) << listing(loaded.warnings);
  EXPECT_NE(warned[0].message.find("falls back to the base colour factor (0.9, 0.8, 0.7)"), std::string::npos)
      << warned[0].message;
  const PatchMesh mesh = mesh_scene(loaded.scene, {1.0});
  for (const Patch& p : mesh.patches) EXPECT_FALSE(p.textured_reflectance);
}

}  // namespace
}  // namespace radbake::scene
