// The Khronos glTF validator (tools/gltf-validator, installed by scripts/setup) on the .glb the
// exporter writes for the project's Cornell box: no errors. Its warnings, infos and hints are
// printed. Skipped, saying why, only when node was not found at configure time
// (and then failed under scripts/test: support/missing_tool.h).
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include <gtest/gtest.h>

#include "cornell_bake.h"
#include "export/scene_glb.h"
#include "support/missing_tool.h"
#include "test_support.h"

namespace radbake::exporter {
namespace {

struct Validation {
  int status = -1;  // the script's exit status: 0 no errors, 1 errors, 2 could not validate
  std::string output;
};

Validation validate(const std::filesystem::path& file) {
  const std::string command = std::string("'") + RADBAKE_NODE + "' '" + RADBAKE_GLTF_VALIDATOR + "/validate.mjs' '" +
                              file.string() + "' 2>&1";
  Validation v;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return v;
  char buffer[4096];
  std::size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) v.output.append(buffer, n);
  const int status = ::pclose(pipe);
  v.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return v;
}

class GltfValidator : public ::testing::Test {
 protected:
  void SetUp() override {
    if (std::string(RADBAKE_NODE).empty())
      RADBAKE_SKIP_FOR_MISSING_TOOL(
          "node was not found when the build was configured, so the Khronos glTF validator cannot run "
          "(Debian: apt-get install nodejs npm, then scripts/setup, then re-run cmake)");
    ASSERT_TRUE(std::filesystem::exists(std::filesystem::path(RADBAKE_GLTF_VALIDATOR) / "node_modules" / "gltf-validator"))
        << "the glTF validator is not installed in " << RADBAKE_GLTF_VALIDATOR << ": run scripts/setup";
  }
};

TEST_F(GltfValidator, FindsNoErrorsInTheCornellBoxGlb) {
  const testing::CornellBake c;
  const std::filesystem::path file = scene::testing::fresh_temp_dir() / "scene.glb";
  write_scene_glb(file, c.scene, c.mesh, c.bake());
  const Validation v = validate(file);
  std::cout << v.output;  // warnings, infos and hints, for the log
  EXPECT_EQ(v.status, 0) << v.output;
  EXPECT_NE(v.output.find(file.string() + ": errors 0,"), std::string::npos) << v.output;
}

// The shared Original Cornell box: its blocks neither reflect nor emit (Kd 0), so they go out as the
// second, occluder primitive.
TEST_F(GltfValidator, FindsNoErrorsInAGlbWithOccluders) {
  const testing::CornellBake c(RADBAKE_SHARED_SCENES "/CornellBox-Original.obj");
  ASSERT_FALSE(c.mesh.occluder_faces.empty());
  const std::filesystem::path file = scene::testing::fresh_temp_dir() / "scene.glb";
  write_scene_glb(file, c.scene, c.mesh, c.bake());
  const Validation v = validate(file);
  std::cout << v.output;
  EXPECT_EQ(v.status, 0) << v.output;
  EXPECT_NE(v.output.find(file.string() + ": errors 0,"), std::string::npos) << v.output;
}

// A lightmap of two pages (surfaces alternating between them): two images, two baked materials,
// a primitive each.
TEST_F(GltfValidator, FindsNoErrorsInAGlbOfTwoLightmapPages) {
  const testing::CornellBake c;
  std::vector<int> page;
  for (int surface : c.mesh.vertex_surface) page.push_back(surface % 2);
  GlbBake bake = c.bake();
  bake.lightmap_pngs = {c.lightmap_png, c.lightmap_png};
  bake.lightmap_page = page;
  const std::filesystem::path file = scene::testing::fresh_temp_dir() / "scene.glb";
  write_scene_glb(file, c.scene, c.mesh, bake);
  const Validation v = validate(file);
  std::cout << v.output;
  EXPECT_EQ(v.status, 0) << v.output;
  EXPECT_NE(v.output.find(file.string() + ": errors 0,"), std::string::npos) << v.output;
}

// The check can fail: the same file with its binary chunk cut short is an error.
TEST_F(GltfValidator, ReportsErrorsInATruncatedGlb) {
  const testing::CornellBake c;
  std::vector<std::uint8_t> bytes = encode_scene_glb(c.scene, c.mesh, c.bake());
  bytes.resize(bytes.size() - 100);
  const std::filesystem::path file = scene::testing::fresh_temp_dir() / "cut.glb";
  std::ofstream(file, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  const Validation v = validate(file);
  EXPECT_EQ(v.status, 1) << v.output;
  EXPECT_EQ(v.output.find(": errors 0,"), std::string::npos) << v.output;
}

}  // namespace
}  // namespace radbake::exporter
