// Per-surface means by name (bench/surface_means.h): area-weighted, refused when names collide, and
// the room reference file read back as written.
#include "bench/surface_means.h"

#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <unistd.h>

#include <gtest/gtest.h>

namespace radbake::bench {
namespace {

TEST(SurfaceMeans, WeighsPatchesByArea) {
  const PatchField field{{0, 1.0, {}, {1, 2, 3}}, {0, 3.0, {}, {5, 6, 7}}, {1, 2.0, {}, {4, 4, 4}}};
  const SurfaceMeans m = surface_means(field, {"floor", "wall"});
  ASSERT_EQ(m.size(), 2u);
  EXPECT_DOUBLE_EQ(m.at("floor").area, 4.0);
  EXPECT_EQ(m.at("floor").elements, 2);
  EXPECT_DOUBLE_EQ(m.at("floor").radiosity.x, (1 + 15) / 4.0);
  EXPECT_DOUBLE_EQ(m.at("floor").radiosity.z, (3 + 21) / 4.0);
  EXPECT_DOUBLE_EQ(m.at("wall").radiosity.y, 4.0);
}

TEST(SurfaceMeans, RefusesTwoSurfacesOfOneNameAndAnUnknownSurface) {
  const PatchField field{{0, 1.0, {}, {1, 1, 1}}, {1, 1.0, {}, {2, 2, 2}}};
  EXPECT_THROW(surface_means(field, {"box", "box"}), std::invalid_argument);
  EXPECT_THROW(surface_means(field, {"box"}), std::invalid_argument);
}

TEST(SurfaceMeans, RelativeErrorIsTheWorstChannel) {
  EXPECT_NEAR(relative_error({1.1, 2.0, 3.0}, {1.0, 2.0, 3.0}), 0.1, 1e-15);
  EXPECT_NEAR(relative_error({1.0, 1.8, 3.0}, {1.0, 2.0, 3.0}), 0.1, 1e-15);
  EXPECT_EQ(relative_error({0, 0, 0}, {0, 0, 0}), 0.0);
  EXPECT_EQ(relative_error({1, 0, 0}, {0, 0, 0}), std::numeric_limits<double>::infinity());
}

TEST(RoomReference, ReadsBackWhatItWrote) {
  RoomReference r;
  r.scene = "scenes/x.obj";
  r.command = "scripts/room-reference";
  r.method = "test";
  r.levels = {2, 4};
  r.patches = {10, 40};
  r.means = {{{"floor", {4.0, 2, {1, 2, 3}}}}, {{"floor", {4.0, 8, {1.1, 2, 3}}}}};
  const auto file = std::filesystem::temp_directory_path() / ("room-reference-" + std::to_string(::getpid()) + ".json");
  write_room_reference(file, r);
  const RoomReference back = read_room_reference(file);
  std::filesystem::remove(file);
  EXPECT_EQ(back.levels, r.levels);
  EXPECT_EQ(back.patches, r.patches);
  ASSERT_EQ(back.means.size(), 2u);
  EXPECT_EQ(back.means[0].at("floor").elements, 2);
  EXPECT_EQ(back.finest().at("floor").elements, 8);
  EXPECT_DOUBLE_EQ(back.finest().at("floor").radiosity.x, 1.1);
  EXPECT_THROW(read_room_reference(file), std::runtime_error);
}

TEST(RoomReference, PointsAreComparedSurfaceBySurface) {
  RoomReference r;
  r.levels = {2, 4};
  r.patches = {2, 8};
  r.means = {{{"floor", {4.0, 1, {1, 1, 1}}}, {"wall", {2.0, 1, {2, 2, 2}}}},
             {{"floor", {4.0, 4, {1, 1, 1}}}, {"wall", {2.0, 4, {2, 2, 2}}}}};
  const SurfaceMeans point{{"floor", {4.0, 3, {1.01, 1, 1}}}, {"wall", {2.0, 2, {2, 2.1, 2}}}};
  std::ostringstream csv;
  write_reference_surfaces_csv(csv, "draft", point, r, true);
  EXPECT_EQ(csv.str(), "point,surface,area,elements,error\ndraft,floor,4,3,0.01\ndraft,wall,2,2,0.05\n");
  const auto [surface, error] = worst_surface(point, r);
  EXPECT_EQ(surface, "wall");
  EXPECT_NEAR(error, 0.05, 1e-12);
  EXPECT_THROW(worst_surface({{"floor", {4.0, 3, {1, 1, 1}}}}, r), std::invalid_argument);
}

}  // namespace
}  // namespace radbake::bench
