// load_scene(InMemoryScene), the fuzz targets' way in: the same loader as load_scene(path), with
// the files a scene names looked up in memory by those names. A real OBJ and its MTL load to the
// same scene and the same diagnostics both ways; a name the memory lacks is a missing file.
#include <filesystem>

#include <gtest/gtest.h>

#include "scene/load_scene.h"
#include "test_support.h"

namespace radbake::scene {
namespace {

using testing::find;
using testing::listing;

TEST(InMemoryScene, CornellBoxLoadsAsFromItsFiles) {
  const LoadResult disk = load_scene(testing::shared_scene("cornell_box.obj"));
  const LoadResult memory = load_scene(
      InMemoryScene{"cornell_box.obj",
                    testing::read_file(testing::shared_scene("cornell_box.obj")),
                    {{"cornell_box.mtl", testing::read_file(testing::shared_scene("cornell_box.mtl"))}}});
  EXPECT_EQ(memory.scene.source, "cornell_box.obj");
  EXPECT_EQ(memory.scene.positions, disk.scene.positions);
  ASSERT_EQ(memory.scene.materials.size(), disk.scene.materials.size());
  ASSERT_GT(disk.scene.materials.size(), 1u);  // the library was read, not only the default
  for (std::size_t m = 0; m < disk.scene.materials.size(); ++m) {
    EXPECT_EQ(memory.scene.materials[m].name, disk.scene.materials[m].name);
    EXPECT_EQ(memory.scene.materials[m].reflectance, disk.scene.materials[m].reflectance);
    EXPECT_EQ(memory.scene.materials[m].emission, disk.scene.materials[m].emission);
  }
  ASSERT_EQ(memory.scene.surfaces.size(), disk.scene.surfaces.size());
  for (std::size_t s = 0; s < disk.scene.surfaces.size(); ++s) {
    EXPECT_EQ(memory.scene.surfaces[s].name, disk.scene.surfaces[s].name);
    EXPECT_EQ(memory.scene.surfaces[s].material, disk.scene.surfaces[s].material);
    EXPECT_EQ(memory.scene.surfaces[s].area, disk.scene.surfaces[s].area);
    ASSERT_EQ(memory.scene.surfaces[s].faces.size(), disk.scene.surfaces[s].faces.size());
    for (std::size_t f = 0; f < disk.scene.surfaces[s].faces.size(); ++f) {
      EXPECT_EQ(memory.scene.surfaces[s].faces[f].vertices, disk.scene.surfaces[s].faces[f].vertices);
      EXPECT_EQ(memory.scene.surfaces[s].faces[f].source_line, disk.scene.surfaces[s].faces[f].source_line);
    }
  }
  // The same diagnostics, each naming the file by the name it was given.
  ASSERT_EQ(memory.warnings.size(), disk.warnings.size()) << listing(memory.warnings) << "\nfrom disk:\n"
                                                          << listing(disk.warnings);
  ASSERT_FALSE(disk.warnings.empty());
  for (std::size_t d = 0; d < disk.warnings.size(); ++d) {
    EXPECT_EQ(memory.warnings[d].file, std::filesystem::path(disk.warnings[d].file).filename().string());
    EXPECT_EQ(memory.warnings[d].line, disk.warnings[d].line);
    EXPECT_EQ(memory.warnings[d].action, disk.warnings[d].action);
    EXPECT_EQ(memory.warnings[d].message, disk.warnings[d].message);
  }
}

TEST(InMemoryScene, ALibraryTheMemoryLacksIsMissingByItsName) {
  const LoadResult r = load_scene(
      InMemoryScene{"room.obj", "mtllib absent.mtl\nusemtl wall\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", {}});
  const auto missing = find(r.warnings, Action::warned, "material library 'absent.mtl' is not there (absent.mtl)");
  ASSERT_EQ(missing.size(), 1u) << listing(r.warnings);
  EXPECT_EQ(missing[0].file, "room.obj");
  EXPECT_EQ(missing[0].line, 1);
  ASSERT_EQ(r.scene.materials.size(), 1u);
  EXPECT_EQ(r.scene.materials[0].name, "default");
}

TEST(InMemoryScene, AnUnknownFormatIsRefusedByItsName) {
  try {
    load_scene(InMemoryScene{"room.ply", "ply\n", {}});
    FAIL() << "loaded";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.file(), "room.ply");
    EXPECT_EQ(e.reason(), "unknown scene format '.ply' (OBJ, glTF and GLB are read)");
  }
}

}  // namespace
}  // namespace radbake::scene
