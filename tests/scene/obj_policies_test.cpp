// Each real-file policy of scene/load_scene.h on a small OBJ the test writes: what is refused
// (with file:line), fixed, dropped or warned, and what the scene looks like afterwards.
#include <cmath>

#include <gtest/gtest.h>

#include "mesh_checks.h"
#include "scene/load_scene.h"
#include "scene/mesher.h"
#include "test_support.h"

namespace radbake::scene {
namespace {

using testing::find;
using testing::listing;

// A 1 × 1 square in z = 0 facing +z, with a material library holding `materials`.
const char* kMaterials =
    "newmtl grey\nKd 0.5 0.5 0.5\n"
    "newmtl lamp\nKd 0.5 0.5 0.5\nKe 1 1 1\n"
    "newmtl black\nKd 0 0 0\n";

struct Written {
  std::filesystem::path obj;
};

Written write_obj(const std::string& obj_text, const std::string& mtl_text = kMaterials) {
  const auto dir = testing::fresh_temp_dir();
  testing::write_file(dir, "m.mtl", mtl_text);
  return {testing::write_file(dir, "scene.obj", obj_text)};
}

SceneError refusal(const std::filesystem::path& path) {
  try {
    load_scene(path);
  } catch (const SceneError& e) {
    return e;
  }
  ADD_FAILURE() << path << " loaded";
  return SceneError("", 0, "");
}

// Refusals: malformed input, with the file and the line.

TEST(ObjRefusals, NanCoordinate) {
  const auto w = write_obj("v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n");
  const SceneError e = refusal(w.obj);
  EXPECT_EQ(e.file(), w.obj.string());
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.reason(), "vertex coordinate 'nan' is not a finite number");
}

TEST(ObjRefusals, InfiniteCoordinate) {
  EXPECT_EQ(refusal(write_obj("v 0 0 0\nv 1e999 0 0\nv 0 1 0\nf 1 2 3\n").obj).line(), 2);
  EXPECT_EQ(refusal(write_obj("v 0 0 0\nv 1 0 0\nv 0 -inf 0\nf 1 2 3\n").obj).line(), 3);
}

TEST(ObjRefusals, MissingCoordinate) { EXPECT_EQ(refusal(write_obj("v 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").obj).line(), 1); }

TEST(ObjRefusals, IndexOutOfRange) {
  const SceneError e = refusal(write_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\n\nf 1 2 4\n").obj);
  EXPECT_EQ(e.line(), 5);
  EXPECT_EQ(e.reason(), "vertex index 4 is out of range (the file has 3 vertices)");
}

TEST(ObjRefusals, RelativeIndexOutOfRange) {
  const SceneError e = refusal(write_obj("v 0 0 0\nv 1 0 0\nf -1 -2 -3\nv 0 1 0\n").obj);
  EXPECT_EQ(e.line(), 3);
}

TEST(ObjRefusals, ZeroIndexAndGarbage) {
  EXPECT_EQ(refusal(write_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n").obj).line(), 4);
  EXPECT_EQ(refusal(write_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n").obj).line(), 4);
}

TEST(ObjRefusals, FaceWithTwoVertices) {
  const SceneError e = refusal(write_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2\n").obj);
  EXPECT_EQ(e.line(), 5);
  EXPECT_EQ(e.reason(), "a face needs at least 3 vertices; this one has 2");
}

TEST(ObjRefusals, EmptyFile) {
  const SceneError e = refusal(write_obj("").obj);
  EXPECT_EQ(e.line(), 0);
  EXPECT_NE(e.reason().find("no faces"), std::string::npos);
}

TEST(ObjRefusals, VerticesOnly) {
  const SceneError e = refusal(write_obj("# nothing but points\nv 0 0 0\nv 1 0 0\nv 0 1 0\n").obj);
  EXPECT_EQ(e.reason(), "the scene has no faces (3 vertices): nothing to solve");
}

TEST(ObjRefusals, OnlyDegenerateFaces) {
  const SceneError e = refusal(write_obj("v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n").obj);
  EXPECT_NE(e.reason().find("no face with an area"), std::string::npos) << e.what();
}

TEST(ObjRefusals, SelfCrossingQuad) {
  // A bow tie with unequal wings (a symmetric one has no net area and is dropped as such).
  const SceneError e = refusal(write_obj("v 0 0 0\nv 2 2 0\nv 2 0 0\nv 0 1 0\nf 1 2 3 4\n").obj);
  EXPECT_EQ(e.line(), 5);
  EXPECT_NE(e.reason().find("crosses itself"), std::string::npos);
}

TEST(ObjRefusals, NothingButOccluders) {
  const SceneError e = refusal(write_obj("mtllib m.mtl\nusemtl black\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").obj);
  EXPECT_NE(e.reason().find("nothing to solve"), std::string::npos);
}

// Fixes, drops and warnings.

TEST(ObjPolicies, MissingMtlGivesTheDefaultGrey) {
  const auto w = write_obj("mtllib absent.mtl\nusemtl wall\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const LoadResult r = load_scene(w.obj);
  const auto missing = find(r.warnings, Action::warned, "material library 'absent.mtl' is not there");
  ASSERT_EQ(missing.size(), 1u) << listing(r.warnings);
  EXPECT_EQ(missing[0].line, 1);
  const auto undefined = find(r.warnings, Action::warned, "material 'wall' is not defined");
  ASSERT_EQ(undefined.size(), 1u);
  EXPECT_EQ(undefined[0].line, 2);
  EXPECT_EQ(find(r.warnings, Action::fixed, "1 face has no material: given 'default', grey reflectance 0.5").size(), 1u);
  ASSERT_EQ(r.scene.materials.size(), 1u);
  EXPECT_EQ(r.scene.materials[0].name, "default");
  EXPECT_EQ(r.scene.materials[0].reflectance, glm::dvec3(0.5));
  EXPECT_EQ(find(r.warnings, Action::warned, "no surface emits light").size(), 1u);
}

TEST(ObjPolicies, ReflectanceAtOrAboveTheLimitIsClampedNeverPassedOn) {
  const auto w = write_obj("mtllib m.mtl\nusemtl hot\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n",
                           "# a comment\nnewmtl hot\nKd 1.5 0.9995 -0.25\nKe 2 -1 0\n");
  const LoadResult r = load_scene(w.obj);
  ASSERT_EQ(r.scene.materials.size(), 1u);
  EXPECT_EQ(r.scene.materials[0].reflectance, glm::dvec3(0.98, 0.98, 0.0));
  EXPECT_EQ(r.scene.materials[0].emission, glm::dvec3(2.0, 0.0, 0.0));
  const auto high = find(r.warnings, Action::fixed, "material 'hot': reflectance (1.5, 0.9995, -0.25)");
  ASSERT_EQ(high.size(), 1u) << listing(r.warnings);
  EXPECT_EQ(high[0].line, 2);
  EXPECT_NE(high[0].file.find("m.mtl"), std::string::npos);
  EXPECT_EQ(find(r.warnings, Action::fixed, "negative reflectance").size(), 1u);
  EXPECT_EQ(find(r.warnings, Action::fixed, "negative emission").size(), 1u);
}

TEST(ObjPolicies, MaxReflectanceIsAnOption) {
  const auto w = write_obj("mtllib m.mtl\nusemtl lamp\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  LoadOptions options;
  options.max_reflectance = 0.4;
  const LoadResult r = load_scene(w.obj, options);
  EXPECT_EQ(r.scene.materials[1].reflectance, glm::dvec3(0.4));
}

TEST(ObjPolicies, ReversedWindingAgainstCoplanarNeighboursIsFlipped) {
  // Two unit squares side by side in z = 0; the second is wound clockwise (faces −z).
  const auto w = write_obj(
      "mtllib m.mtl\nusemtl grey\n"
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0\n"
      "f 1 2 3 4\n"
      "f 2 3 6 5\n"
      "usemtl lamp\nv 0 0 1\nv 0 1 1\nv 1 0 1\nf 7 8 9\n");
  const LoadResult r = load_scene(w.obj);
  const auto flipped = find(r.warnings, Action::fixed, "reversed winding, flipped");
  ASSERT_EQ(flipped.size(), 1u) << listing(r.warnings);
  EXPECT_EQ(flipped[0].line, 10);
  ASSERT_EQ(r.scene.surfaces.size(), 2u);
  const Surface& floor = r.scene.surfaces[0];
  EXPECT_EQ(floor.faces.size(), 2u);
  EXPECT_EQ(floor.normal, glm::dvec3(0.0, 0.0, 1.0));
  EXPECT_DOUBLE_EQ(floor.area, 2.0);
  testing::expect_well_formed(r.scene, mesh_scene(r.scene, {0.25}));
}

TEST(ObjPolicies, TJunctionBetweenCoplanarFacesIsRepaired) {
  // A 2 × 1 rectangle under two unit squares: their shared corner (1, 1) lies inside its top edge.
  const auto w = write_obj(
      "mtllib m.mtl\nusemtl lamp\n"
      "v 0 0 0\nv 2 0 0\nv 2 1 0\nv 0 1 0\nv 1 1 0\nv 0 2 0\nv 1 2 0\nv 2 2 0\n"
      "f 1 2 3 4\n"
      "f 4 5 7 6\n"
      "f 5 3 8 7\n");
  const LoadResult r = load_scene(w.obj);
  const auto repaired = find(r.warnings, Action::fixed, "1 vertex of coplanar neighbours lie on its edges");
  ASSERT_EQ(repaired.size(), 1u) << listing(r.warnings);
  EXPECT_EQ(repaired[0].line, 11);
  ASSERT_EQ(r.scene.surfaces.size(), 1u);
  EXPECT_EQ(r.scene.surfaces[0].faces[0].vertices.size(), 5u);
  for (double size : {1.0, 0.3, 0.25}) testing::expect_well_formed(r.scene, mesh_scene(r.scene, {size}));
}

TEST(ObjPolicies, ExactDuplicateIsDropped) {
  const auto w = write_obj("mtllib m.mtl\nusemtl lamp\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\nf 2 3 4 1\n");
  const LoadResult r = load_scene(w.obj);
  const auto dup = find(r.warnings, Action::dropped, "with the same material: a duplicate");
  ASSERT_EQ(dup.size(), 1u) << listing(r.warnings);
  EXPECT_EQ(dup[0].line, 8);
  EXPECT_DOUBLE_EQ(r.scene.surfaces.at(0).area, 1.0);
}

TEST(ObjPolicies, InsetOfAnotherMaterialIsKeptAndWarned) {
  // A lamp drawn on top of a ceiling tile, facing the same way: the author meant it, the area
  // under it counts twice until the ceiling is cut.
  const auto w = write_obj(
      "mtllib m.mtl\nusemtl grey\nv 0 0 0\nv 4 0 0\nv 4 4 0\nv 0 4 0\nf 1 2 3 4\n"
      "usemtl lamp\nv 1 1 0\nv 2 1 0\nv 2 2 0\nv 1 2 0\nf 5 6 7 8\n");
  const LoadResult r = load_scene(w.obj);
  const auto inset = find(r.warnings, Action::warned, "cut a hole in the outer face");
  ASSERT_EQ(inset.size(), 1u) << listing(r.warnings);
  EXPECT_EQ(inset[0].line, 13);
  EXPECT_EQ(r.scene.surfaces.size(), 2u);
}

TEST(ObjPolicies, PartialOverlapIsKeptAndWarned) {
  const auto w = write_obj(
      "mtllib m.mtl\nusemtl lamp\nv 0 0 0\nv 2 0 0\nv 2 2 0\nv 0 2 0\nf 1 2 3 4\n"
      "v 1 1 0\nv 3 1 0\nv 3 3 0\nv 1 3 0\nf 5 6 7 8\n");
  const LoadResult r = load_scene(w.obj);
  const auto overlap = find(r.warnings, Action::warned, "overlap in one plane (25% of the smaller)");
  ASSERT_EQ(overlap.size(), 1u) << listing(r.warnings);
  EXPECT_EQ(r.scene.surfaces.size(), 2u);
}

TEST(ObjPolicies, FaceWithoutAreaIsDropped) {
  const auto w = write_obj("mtllib m.mtl\nusemtl lamp\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 0 0\nf 1 2 3\nf 1 2 4\nf 1 1 2\n");
  const LoadResult r = load_scene(w.obj);
  const auto collinear = find(r.warnings, Action::dropped, "has no area (its vertices are collinear)");
  ASSERT_EQ(collinear.size(), 1u) << listing(r.warnings);
  EXPECT_EQ(collinear[0].line, 8);
  const auto repeated = find(r.warnings, Action::dropped, "fewer than 3 distinct vertices");
  ASSERT_EQ(repeated.size(), 1u);
  EXPECT_EQ(repeated[0].line, 9);
}

TEST(ObjPolicies, NonPlanarPentagonIsSplitIntoTriangles) {
  const auto w = write_obj("mtllib m.mtl\nusemtl lamp\nv 0 0 0\nv 2 0 0\nv 3 1 0.5\nv 1 2 0\nv -1 1 0\nf 1 2 3 4 5\n");
  const LoadResult r = load_scene(w.obj);
  ASSERT_EQ(find(r.warnings, Action::fixed, "split into 3 triangles").size(), 1u) << listing(r.warnings);
  ASSERT_EQ(r.scene.surfaces.size(), 1u);
  EXPECT_FALSE(r.scene.surfaces[0].planar);
  testing::expect_well_formed(r.scene, mesh_scene(r.scene, {0.4}));
}

TEST(ObjPolicies, LinesAndPointsAreIgnoredWithANote) {
  const auto w = write_obj("mtllib m.mtl\nusemtl lamp\nv 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\np 3\nf 1 2 3\n");
  const LoadResult r = load_scene(w.obj);
  const auto ignored = find(r.warnings, Action::noted, "2 line or point statements ignored");
  ASSERT_EQ(ignored.size(), 1u) << listing(r.warnings);
  EXPECT_EQ(ignored[0].line, 6);
}

TEST(ObjPolicies, UnitsOptionOverridesTheGuess) {
  const auto w = write_obj("mtllib m.mtl\nusemtl lamp\nv 0 0 0\nv 300 0 0\nv 0 300 0\nf 1 2 3\n");
  const LoadResult guessed = load_scene(w.obj);
  EXPECT_EQ(guessed.scene.metres_per_unit, 0.001);
  LoadOptions options;
  options.metres_per_unit = 0.01;
  const LoadResult told = load_scene(w.obj, options);
  EXPECT_EQ(told.scene.metres_per_unit, 0.01);
  EXPECT_EQ(told.scene.units_source, UnitsSource::option);
  EXPECT_TRUE(find(told.warnings, Action::noted, "no units").empty());
}

TEST(ObjPolicies, DiagnosticsPrintLikeCompilerMessages) {
  const Diagnostic d{"box.obj", 12, Action::fixed, "something"};
  EXPECT_EQ(to_string(d), "box.obj:12: fixed: something");
  EXPECT_EQ(to_string(Diagnostic{"box.obj", 0, Action::noted, "x"}), "box.obj: note: x");
}

}  // namespace
}  // namespace radbake::scene
