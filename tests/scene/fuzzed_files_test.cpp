// Inputs the scene fuzz targets (tests/fuzz) found, each reduced to the file that shows it: the
// loader must refuse them with a SceneError naming what is wrong, or load them, never throw
// something else or reach undefined behaviour.
#include <gtest/gtest.h>

#include "scene/load_scene.h"
#include "scene/weld.h"
#include "test_support.h"

namespace radbake::scene {
namespace {

std::string refusal(const std::string& name, const std::string& text) {
  const auto path = testing::write_file(testing::fresh_temp_dir(), name, text);
  try {
    load_scene(path);
  } catch (const SceneError& e) {
    return e.reason();
  }
  ADD_FAILURE() << name << " loaded";
  return {};
}

// One triangle whose POSITION is accessor `position`; the file has one accessor, with `view`.
std::string one_triangle(int position, const std::string& view) {
  return R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": )" +
         std::to_string(position) + R"(}}]}],
    "buffers": [{"uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA", "byteLength": 36}],
    "bufferViews": [{"buffer": 0, "byteLength": 36}],
    "accessors": [{)" +
         view + R"("componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]}]})";
}

TEST(FuzzedFiles, GltfPositionNamingAMissingAccessorIsRefusedByPrimitive) {
  // Was std::out_of_range from vector::at, with no file or primitive named.
  EXPECT_EQ(refusal("missing-accessor.gltf", one_triangle(9, R"("bufferView": 0, )")),
            "meshes[0].primitives[0]: accessor 9 does not exist (the file has 1)");
}

TEST(FuzzedFiles, GltfAccessorWithoutABufferViewIsRefusedByPrimitive) {
  // Was std::out_of_range too: the view was looked up (as view 0) before it was checked.
  EXPECT_EQ(refusal("no-view.gltf", one_triangle(0, R"("bufferView": 4, )")),
            "meshes[0].primitives[0]: accessor has no buffer view");
  EXPECT_NO_THROW(
      load_scene(testing::write_file(testing::fresh_temp_dir(), "good.gltf", one_triangle(0, R"("bufferView": 0, )"))));
}

TEST(FuzzedFiles, PointsFarFromTheOriginWeldWithoutOverflowingTheirCells) {
  // 1e30 / 2e-6 is no 64-bit cell index: the conversion was undefined (clang's UBSan in the fuzz
  // preset reports it; GCC's -fsanitize=undefined leaves float-cast-overflow out). Far points
  // share the clamped cell, and the distance test still tells them apart.
  const Weld w = weld_positions({{1e30, 0, 0}, {1e30, 0, 0}, {-1e30, 0, 0}, {0, 0, 0}, {1e30, 1, 0}}, 1e-6);
  EXPECT_EQ(w.index, (std::vector<int>{0, 0, 1, 2, 3}));
  EXPECT_EQ(w.positions.size(), 4u);
}

}  // namespace
}  // namespace radbake::scene
