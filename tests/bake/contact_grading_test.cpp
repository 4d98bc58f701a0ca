// --contact-grading (scene::MeshOptions::contact_grading) through the bake: a geometry input
// (another grading is another mesh, so everything re-runs), recorded in report.json, and refused
// by name out of range.
#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "bake/baker.h"
#include "bake/resolved_settings.h"
#include "scene/load_scene.h"
#include "test_support.h"

namespace radbake::bake {
namespace {

using scene::testing::fresh_temp_dir;
using scene::testing::project_scene;

TEST(ContactGrading, IsAGeometryInputTheReportRecords) {
  const auto dir = fresh_temp_dir();
  BakeOptions o;
  o.scene = project_scene("long-room.obj");  // the cabinet and the shelf stand on its walls and floor
  o.out = dir / "out";
  o.cache_dir = dir / "cache";
  o.quality = Quality::draft;
  const BakeResult graded = Baker().bake(o);
  EXPECT_EQ(graded.report.scene.contact_grading, scene::kContactGrading);
  o.contact_grading = 0.0;
  const BakeResult plain = Baker().bake(o);
  EXPECT_EQ(plain.report.scene.contact_grading, 0.0);
  // The graded rows beside the cabinet and the shelf are patches of their own (641 against 473
  // patches at draft, docs/bench/furnished-rooms.md), and the re-bake into the same folder
  // recomputes the form factors rather than reusing them.
  EXPECT_GT(graded.report.scene.patches, plain.report.scene.patches);
  const std::vector<std::string> ran = plain.report.stages.ran();
  EXPECT_NE(std::find(ran.begin(), ran.end(), "form_factors"), ran.end());
  EXPECT_NE(std::find(ran.begin(), ran.end(), "solve"), ran.end());
  std::filesystem::remove_all(dir);
}

TEST(ContactGrading, OutOfRangeIsRefusedByName) {
  const scene::Scene scene = scene::load_scene(project_scene("cornell-box.obj")).scene;
  BakeOptions o;
  o.contact_grading = 1.5;
  try {
    resolve_settings(o, scene);
    FAIL() << "accepted a grading of 1.5 patch sizes";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "contact grading 1.500000 is not in [0, 1] patch sizes");
  }
  o.contact_grading = 1.0;
  EXPECT_EQ(resolve_settings(o, scene).contact_grading, 1.0);
}

}  // namespace
}  // namespace radbake::bake
