#include "render/choose_camera.h"

#include <map>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "render/camera_placement.h"
#include "render/rasteriser.h"
#include "scene/load_scene.h"
#include "test_meshes.h"

namespace radbake::render {
namespace {

struct Cornell {
  scene::Scene scene;
  scene::PatchMesh mesh;
  std::vector<ViewTriangle> triangles;
  Cornell() {
    scene = scene::load_scene(RADBAKE_PROJECT_SCENES "/cornell-box.obj").scene;
    mesh = scene::mesh_scene(scene);
    triangles = view_triangles(scene, mesh);
  }
  int surface(const std::string& name) const {
    for (std::size_t s = 0; s < scene.surfaces.size(); ++s)
      if (scene.surfaces[s].name == name) return static_cast<int>(s);
    ADD_FAILURE() << "no surface " << name;
    return -1;
  }
};

const Cornell& cornell() {
  static const Cornell c;
  return c;
}

std::string error_of(const std::string& camera_text) {
  const Cornell& c = cornell();
  try {
    choose_camera(c.scene, c.mesh, c.triangles, camera_text, 1.0);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

// Every vertex carries its surface's index + 1, so each pixel says which surface it shows.
TEST(DefaultCamera, SeesTheCornellBoxThroughItsOpenFrontWithAllFiveWalls) {
  const Cornell& c = cornell();
  const ChosenCamera chosen = choose_camera(c.scene, c.mesh, c.triangles, std::nullopt, 1.0);
  EXPECT_EQ(chosen.description, "default: from outside the open -z side");
  EXPECT_LT(chosen.camera.eye.z, 0.0);
  EXPECT_GT(chosen.camera.target.z, 0.0);

  std::vector<glm::dvec3> values;
  for (int s : c.mesh.vertex_surface) values.push_back(glm::dvec3(s + 1));
  const int n = 128;
  const image::LinearImage image = render_view(c.mesh, c.triangles, values, chosen.camera, {.width = n, .height = n});
  std::map<int, int> pixels;         // surface → pixel count
  std::map<int, double> column_sum;  // surface → sum of its pixels' columns
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const float v = image.at(x, y).r;
      ASSERT_EQ(v, std::round(v)) << "pixel " << x << ", " << y << " mixes surfaces";
      const int s = static_cast<int>(v) - 1;
      ++pixels[s];
      column_sum[s] += x;
    }
  for (const char* wall : {"floor", "ceiling", "back_wall", "left_wall", "right_wall"}) {
    const int s = c.surface(wall);
    EXPECT_GT(pixels[s], n * n / 50) << wall << " shows in " << pixels[s] << " pixels";
  }
  // The whole box fits with its 5% margin: the image's border rows and columns are background.
  for (int k = 0; k < n; ++k) {
    EXPECT_EQ(image.at(k, 0).r, 0.0f);
    EXPECT_EQ(image.at(0, k).r, 0.0f);
    EXPECT_EQ(image.at(k, n - 1).r, 0.0f);
    EXPECT_EQ(image.at(n - 1, k).r, 0.0f);
  }
  // Seen from the front with y up, the red "left" wall is on the left and the green "right" one on the right.
  const int left = c.surface("left_wall"), right = c.surface("right_wall");
  EXPECT_LT(column_sum[left] / pixels[left], n / 4.0);
  EXPECT_GT(column_sum[right] / pixels[right], 3.0 * n / 4.0);
}

TEST(DefaultCamera, LooksAtTheFrontOfALoneQuadAndIntoAClosedRoom) {
  // A quad facing +z: its +z side is open (the quad faces out of it), its −z side closed.
  const scene::PatchMesh quad = testing::quads({{{{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0}}}});
  const scene::Scene quad_scene = testing::scene_for(quad, 1);
  const ChosenCamera seen = default_camera(quad, view_triangles(quad_scene, quad), 2.0);
  EXPECT_EQ(seen.description, "default: from outside the open +z side");
  EXPECT_GT(seen.camera.eye.z, 0.0);
  // 2 × 1 into a 2:1 image at 40°: the eye 1.05 · 0.5 / tan 20° in front.
  EXPECT_NEAR(seen.camera.eye.z, 1.05 * 0.5 / std::tan(20.0 * std::acos(-1.0) / 180.0), 1e-12);

  // A unit room, all six walls facing in.
  const scene::PatchMesh room = testing::quads({
      {{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}},  // z = 0, facing +z
      {{{0, 0, 1}, {0, 1, 1}, {1, 1, 1}, {1, 0, 1}}},  // z = 1, facing −z
      {{{0, 0, 0}, {0, 1, 0}, {0, 1, 1}, {0, 0, 1}}},  // x = 0, facing +x
      {{{1, 0, 0}, {1, 0, 1}, {1, 1, 1}, {1, 1, 0}}},  // x = 1, facing −x
      {{{0, 0, 0}, {0, 0, 1}, {1, 0, 1}, {1, 0, 0}}},  // y = 0, facing +y
      {{{0, 1, 0}, {1, 1, 0}, {1, 1, 1}, {0, 1, 1}}},  // y = 1, facing −y
  });
  const scene::Scene room_scene = testing::scene_for(room, 6);
  const std::vector<ViewTriangle> room_triangles = view_triangles(room_scene, room);
  for (const ViewTriangle& t : room_triangles)
    ASSERT_GT(glm::dot(t.normal, glm::dvec3(0.5) - room.positions[static_cast<std::size_t>(t.vertices[0])]), 0.0);
  const ChosenCamera inside = choose_camera(room_scene, room, room_triangles, std::nullopt, 1.0);
  EXPECT_EQ(inside.camera.eye, glm::dvec3(0.5));
  EXPECT_EQ(inside.camera.vertical_fov_degrees, 90.0);
}

TEST(ChooseCamera, TakesTheOptionThenTheScenesCamera) {
  Cornell c = cornell();
  const ChosenCamera given = choose_camera(c.scene, c.mesh, c.triangles, "278,273,-800,278,273,0,0,1,0,39.3", 1.0);
  EXPECT_EQ(given.description, "--camera");
  EXPECT_EQ(given.camera.eye, glm::dvec3(278, 273, -800));

  c.scene.camera = scene::Camera{"published", {278, 273, -800}, {0, 0, 1}, {0, 1, 0}, 0.5, 1.0};
  const ChosenCamera own = choose_camera(c.scene, c.mesh, c.triangles, std::nullopt, 1.0);
  EXPECT_EQ(own.description, "the scene's camera 'published'");
  EXPECT_NEAR(own.camera.vertical_fov_degrees, 0.5 * 180.0 / std::acos(-1.0), 1e-12);
  EXPECT_EQ(own.camera.eye, glm::dvec3(278, 273, -800));

  c.scene.camera->vertical_fov_radians = 0.0;  // orthographic
  const ChosenCamera fallback = choose_camera(c.scene, c.mesh, c.triangles, std::nullopt, 1.0);
  EXPECT_NE(fallback.description.find("'published' is orthographic"), std::string::npos) << fallback.description;
}

TEST(CameraPlacement, RefusesAnEyeInsideTheTallBlockAtAnyHeight) {
  // The tall block stands on the floor with no bottom face: low in it, the floor is seen from the
  // front in the directions that point down, still fewer than the block's walls from behind.
  for (const char* text : {"368,200,350,0,200,350,0,1,0,40", "368,15,350,0,15,350,0,1,0,40"}) {
    const std::string e = error_of(text);
    EXPECT_NE(e.find("is inside a solid"), std::string::npos) << text << ": " << e;
    EXPECT_NE(e.find("'tall_block'"), std::string::npos) << e;
  }
}

TEST(CameraPlacement, RefusesAnEyeInAWall) {
  const std::string e = error_of("278,273,559.2,278,273,0,0,1,0,40");
  EXPECT_NE(e.find("the eye (278, 273, 559.2) is in surface 'back_wall'"), std::string::npos) << e;
}

TEST(CameraPlacement, AllowsEyesInsideTheBoxAndBehindItsBackWall) {
  EXPECT_EQ(error_of("278,273,100,278,273,559,0,1,0,60"), "");     // inside the box, looking at the back wall
  EXPECT_EQ(error_of("278,273,1500,278,273,0,0,1,0,40"), "");      // behind it, looking at its back
  EXPECT_EQ(error_of("278,273,559.9,278,273,1000,0,1,0,40"), "");  // just behind it, looking away
}

// What a camera behind the back wall sees: the wall's back, drawn in the back-face colour.
TEST(CameraPlacement, BehindTheBackWallTheViewShowsItsBack) {
  const Cornell& c = cornell();
  const ViewCamera behind = parse_camera("278,273,1500,278,273,0,0,1,0,40");
  RenderOptions options{.width = 16, .height = 16};
  options.back_face = {0.5f, 0.25f, 0.125f};
  const image::LinearImage image = render_view(
      c.mesh, c.triangles, std::vector<glm::dvec3>(c.mesh.positions.size(), glm::dvec3(1.0)), behind, options);
  EXPECT_EQ(image.at(8, 8), options.back_face);
}

}  // namespace
}  // namespace radbake::render
