// Meshing along contacts (scene/contact_lines.h): a surface touched by other geometry (a box on a
// floor, a cabinet against a wall, a thin shelf in a wall) is split along the contact lines, so
// no patch has corners on both sides of one; geometry within the tolerance of the plane counts as
// touching, farther does not; a contact along the surface's own boundary cuts nothing.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <glm/glm.hpp>

#include "mesh_checks.h"
#include "scene/contact_lines.h"
#include "scene/delaunay_flip.h"
#include "scene/mesher.h"
#include "scene/surface_size.h"

namespace radbake::scene {
namespace {

using testing::expect_well_formed;
using testing::patch_area;

struct Builder {
  Scene scene;
  Builder() { scene.materials.push_back(Material{.name = "m"}); }

  // A surface of one polygon, counter-clockwise seen from its front.
  int add(const std::string& name, const std::vector<glm::dvec3>& polygon) {
    Surface s;
    s.name = name;
    Face f;
    for (const glm::dvec3& p : polygon) {
      f.vertices.push_back(static_cast<int>(scene.positions.size()));
      scene.positions.push_back(p);
    }
    glm::dvec3 n(0.0);
    for (std::size_t k = 0; k < polygon.size(); ++k) n += glm::cross(polygon[k], polygon[(k + 1) % polygon.size()]);
    s.faces.push_back(f);
    s.area = 0.5 * glm::length(n);
    s.normal = n / glm::length(n);
    scene.surfaces.push_back(s);
    return static_cast<int>(scene.surfaces.size()) - 1;
  }

  // The faces of the box lo..hi that face outward, but for its bottom (y = lo.y) and its back (z = lo.z)
  // when asked: those lie in the floor or wall it touches (the loader drops them there).
  void box(const std::string& name, glm::dvec3 lo, glm::dvec3 hi, bool bottom, bool back) {
    const double x0 = lo.x, y0 = lo.y, z0 = lo.z, x1 = hi.x, y1 = hi.y, z1 = hi.z;
    add(name + "_top", {{x0, y1, z0}, {x0, y1, z1}, {x1, y1, z1}, {x1, y1, z0}});
    add(name + "_left", {{x0, y0, z0}, {x0, y0, z1}, {x0, y1, z1}, {x0, y1, z0}});
    add(name + "_right", {{x1, y0, z0}, {x1, y1, z0}, {x1, y1, z1}, {x1, y0, z1}});
    add(name + "_front", {{x0, y0, z1}, {x1, y0, z1}, {x1, y1, z1}, {x0, y1, z1}});
    if (bottom) add(name + "_bottom", {{x0, y0, z0}, {x1, y0, z0}, {x1, y0, z1}, {x0, y0, z1}});
    if (back) add(name + "_back", {{x0, y0, z0}, {x0, y1, z0}, {x1, y1, z0}, {x1, y0, z0}});
  }
};

// A floor 4 × 4 at y = 0 facing up, and a wall 4 × 3 at z = 0 facing +z.
int floor_of(Builder& b) { return b.add("floor", {{0, 0, 0}, {0, 0, 4}, {4, 0, 4}, {4, 0, 0}}); }
int wall_of(Builder& b) { return b.add("wall", {{0, 0, 0}, {4, 0, 0}, {4, 3, 0}, {0, 3, 0}}); }

// The patches of `surface` with corners on both sides (farther than 1e-9) of the line through
// `point` along `direction` in the surface's plane (contacts square to the surface are cut as
// whole lines).
int patches_across(const PatchMesh& mesh, int surface, glm::dvec3 point, glm::dvec3 direction) {
  int count = 0;
  for (const Patch& p : mesh.patches) {
    if (p.surface != surface) continue;
    const glm::dvec3 across = glm::cross(p.normal, direction);
    double lo = 0.0, hi = 0.0;
    for (int k = 0; k < p.vertex_count; ++k) {
      const double d = glm::dot(mesh.positions[static_cast<std::size_t>(p.vertices[static_cast<std::size_t>(k)])] - point,
                                across);
      lo = std::min(lo, d);
      hi = std::max(hi, d);
    }
    count += lo < -1e-9 && hi > 1e-9;
  }
  return count;
}

int patches_of(const PatchMesh& mesh, int surface) {
  int count = 0;
  for (const Patch& p : mesh.patches) count += p.surface == surface;
  return count;
}

const glm::dvec3 kX{1, 0, 0}, kY{0, 1, 0}, kZ{0, 0, 1};

TEST(ContactLines, BoxOnAFloorSplitsTheFloorAlongItsFootprint) {
  Builder b;
  const int floor = floor_of(b);
  b.box("box", {1.0, 0.0, 1.3}, {2.2, 0.8, 2.1}, false, true);
  const PatchMesh mesh = mesh_scene(b.scene, {.patch_size = 1.5, .contact_grading = 0.0, .min_pieces_across = 0});
  // Unsplit, 1.5 cuts the floor 3 × 3 and every footprint edge crosses patches.
  EXPECT_EQ(patches_across(mesh, floor, {1.0, 0, 0}, kZ), 0);
  EXPECT_EQ(patches_across(mesh, floor, {2.2, 0, 0}, kZ), 0);
  EXPECT_EQ(patches_across(mesh, floor, {0, 0, 1.3}, kX), 0);
  EXPECT_EQ(patches_across(mesh, floor, {0, 0, 2.1}, kX), 0);
  // x: 0–1 | 1–2.2 | 2.2–4 → 1 + 1 + 2 pieces; z: 0–1.3 | 1.3–2.1 | 2.1–4 → 1 + 1 + 2.
  EXPECT_EQ(patches_of(mesh, floor), 16);
  EXPECT_NEAR(patch_area(mesh, floor), 16.0, 1e-12);
  expect_well_formed(b.scene, mesh);
}

TEST(ContactLines, CabinetAgainstAWallSplitsTheWallAndTheFloor) {
  Builder b;
  const int floor = floor_of(b);
  const int wall = wall_of(b);
  b.box("cabinet", {1.5, 0.0, 0.0}, {2.5, 0.9, 0.5}, false, false);
  const PatchMesh mesh = mesh_scene(b.scene, {.patch_size = 2.0, .contact_grading = 0.0, .min_pieces_across = 0});
  EXPECT_EQ(patches_across(mesh, wall, {1.5, 0, 0}, kY), 0);
  EXPECT_EQ(patches_across(mesh, wall, {2.5, 0, 0}, kY), 0);
  EXPECT_EQ(patches_across(mesh, wall, {0, 0.9, 0}, kX), 0);
  EXPECT_EQ(patches_across(mesh, floor, {0, 0, 0.5}, kX), 0);
  EXPECT_EQ(patches_across(mesh, floor, {1.5, 0, 0}, kZ), 0);
  // The wall's x cuts 1.5 | 1 | 1.5 → 1 + 1 + 1, y 0.9 | 2.1 → 1 + 2.
  EXPECT_EQ(patches_of(mesh, wall), 9);
  expect_well_formed(b.scene, mesh);
}

TEST(ContactLines, ThinShelfInAWallGetsItsOwnStripOfWall) {
  Builder b;
  const int wall = wall_of(b);
  b.box("shelf", {0.8, 1.5, 0.0}, {2.0, 1.52, 0.25}, true, false);
  const PatchMesh mesh = mesh_scene(b.scene, {.patch_size = 1.0, .min_pieces_across = 0});
  EXPECT_EQ(patches_across(mesh, wall, {0, 1.5, 0}, kX), 0);
  EXPECT_EQ(patches_across(mesh, wall, {0, 1.52, 0}, kX), 0);
  EXPECT_EQ(patches_across(mesh, wall, {0.8, 0, 0}, kY), 0);
  EXPECT_EQ(patches_across(mesh, wall, {2.0, 0, 0}, kY), 0);
  // The 2 cm strip behind the shelf: patches 0.02 high.
  int strip = 0;
  for (const Patch& p : mesh.patches) strip += p.surface == wall && std::abs(p.centroid.y - 1.51) < 1e-9;
  EXPECT_GT(strip, 0);
  expect_well_formed(b.scene, mesh);
}

// The distinct heights (to 1e-9) of `surface`'s patch corners: its grid's horizontal lines.
std::vector<double> heights_of(const PatchMesh& mesh, int surface) {
  std::vector<double> ys;
  for (const Patch& p : mesh.patches)
    if (p.surface == surface)
      for (int k = 0; k < p.vertex_count; ++k)
        ys.push_back(mesh.positions[static_cast<std::size_t>(p.vertices[static_cast<std::size_t>(k)])].y);
  std::sort(ys.begin(), ys.end());
  ys.erase(std::unique(ys.begin(), ys.end(), [](double a, double b) { return std::abs(a - b) < 1e-9; }), ys.end());
  return ys;
}

TEST(ContactLines, GradingPutsARowAQuarterOfAPatchWideBesideEachContact) {
  Builder b;
  const int wall = wall_of(b);
  b.box("cabinet", {1.5, 0.0, 0.0}, {2.5, 0.9, 0.5}, false, false);
  const PatchMesh mesh = mesh_scene(b.scene, {.patch_size = 1.0, .contact_grading = 0.25, .min_pieces_across = 0});
  // The cabinet's top edge at 0.9 gets lines 0.25 below and above; then the grid: 0.9 → 3 in
  // ceil(1.85 / 1) = 2 rows above 1.15, 0 → 0.65 in one.
  const std::vector<double> ys = heights_of(mesh, wall);
  ASSERT_EQ(ys.size(), 6u);
  EXPECT_NEAR(ys[1], 0.65, 1e-12);
  EXPECT_NEAR(ys[2], 0.9, 1e-12);
  EXPECT_NEAR(ys[3], 1.15, 1e-12);
  // Its sides at 1.5 and 2.5 likewise: no patch crosses 1.25, 1.75, 2.25 or 2.75.
  for (const double x : {1.25, 1.75, 2.25, 2.75}) EXPECT_EQ(patches_across(mesh, wall, {x, 0, 0}, kY), 0) << x;
  EXPECT_NEAR(patch_area(mesh, wall), 12.0, 1e-12);
  expect_well_formed(b.scene, mesh);
}

TEST(ContactLines, GradingLeavesNoLineWithinHalfAStepOfAnother) {
  Builder b;
  const int wall = wall_of(b);
  b.box("shelf", {0.8, 1.5, 0.0}, {2.0, 1.52, 0.25}, true, false);
  const PatchMesh mesh = mesh_scene(b.scene, {.patch_size = 1.0, .contact_grading = 0.25, .min_pieces_across = 0});
  // Contacts at 1.5 and 1.52, taken in order of height: 1.5's lines 1.25 and 1.75 are graded,
  // 1.52's 1.27 and 1.77 are not (0.02 from those), nor is anything inside the 2 cm strip.
  const std::vector<double> ys = heights_of(mesh, wall);
  for (std::size_t k = 1; k < ys.size(); ++k)
    if (ys[k] > 1.0 && ys[k] < 2.0) {
      EXPECT_GE(ys[k] - ys[k - 1], 0.02 - 1e-12) << ys[k];
    }
  std::vector<double> near_shelf;
  for (double y : ys)
    if (y > 1.0 && y < 2.0) near_shelf.push_back(y);
  ASSERT_EQ(near_shelf.size(), 4u);
  EXPECT_NEAR(near_shelf[0], 1.25, 1e-12);
  EXPECT_NEAR(near_shelf[1], 1.5, 1e-12);
  EXPECT_NEAR(near_shelf[2], 1.52, 1e-12);
  EXPECT_NEAR(near_shelf[3], 1.75, 1e-12);
  expect_well_formed(b.scene, mesh);
}

TEST(ContactLines, ASurfaceOnePatchAcrossIsNotGraded) {
  Builder b;
  const int floor = floor_of(b);
  b.box("box", {1.0, 0.0, 1.3}, {2.2, 0.8, 2.1}, false, true);
  // A patch size above the floor's side: it is cut along the footprint only (3 × 3), as the
  // reference meshes, meshed with a patch size above every cell, keep their cells.
  const PatchMesh mesh = mesh_scene(b.scene, {.patch_size = 5.0, .contact_grading = 0.25, .min_pieces_across = 0});
  EXPECT_EQ(patches_of(mesh, floor), 9);
}

TEST(ContactLines, NearlyTouchingCountsWithinTheToleranceOnly) {
  for (const auto& [gap, split] :
       std::vector<std::pair<double, bool>>{{0.0, true}, {0.003, true}, {0.005, false}, {0.1, false}}) {
    Builder b;
    const int floor = floor_of(b);
    b.box("box", {1.0, gap, 1.3}, {2.2, 0.8, 2.1}, true, true);
    // Extent 4: the default tolerance 1e-3 is 4 mm.
    const PatchMesh mesh = mesh_scene(b.scene, {.patch_size = 1.5, .contact_grading = 0.0, .min_pieces_across = 0});
    EXPECT_EQ(patches_across(mesh, floor, {1.0, 0, 0}, kZ) == 0, split) << gap;
    EXPECT_EQ(patches_of(mesh, floor), split ? 16 : 9) << gap;
    expect_well_formed(b.scene, mesh);
  }
  Builder b;
  const int floor = floor_of(b);
  b.box("box", {1.0, 0.003, 1.3}, {2.2, 0.8, 2.1}, true, true);
  const PatchMesh exact = mesh_scene(b.scene, {.patch_size = 1.5, .contact_tolerance = 0.0, .min_pieces_across = 0});
  EXPECT_EQ(patches_of(exact, floor), 9);
}

TEST(ContactLines, ContactAlongTheBoundaryCutsNothing) {
  Builder b;
  const int floor = floor_of(b);
  const int wall = wall_of(b);
  const PatchMesh mesh = mesh_scene(b.scene, {.patch_size = 1.5, .min_pieces_across = 0});
  EXPECT_EQ(patches_of(mesh, floor), 9);
  EXPECT_EQ(patches_of(mesh, wall), 6);
}

// A square footprint turned by `angle` about (x, z) on the floor: its four sides, no bottom (the
// Cornell box's blocks have none).
std::vector<glm::dvec3> turned_box(Builder& b, const std::string& name, double x, double z, double side, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  std::vector<glm::dvec3> corners;
  for (const auto& [u, v] : std::vector<std::pair<double, double>>{{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}})
    corners.push_back({x + side * (c * u - s * v), 0.0, z + side * (s * u + c * v)});
  for (std::size_t k = 0; k < 4; ++k) {
    const glm::dvec3 a = corners[k], d = corners[(k + 1) % 4];
    b.add(name + std::to_string(k), {a, d, d + glm::dvec3(0, 1, 0), a + glm::dvec3(0, 1, 0)});
  }
  return corners;
}

// The patches of `surface` with a point of the segment a–b (at 1/64 steps, ends excluded) strictly
// inside them (farther than 1e-9 inside every edge): 0 when the segment runs along patch edges.
int patches_straddling(const PatchMesh& mesh, int surface, glm::dvec3 a, glm::dvec3 b) {
  int count = 0;
  for (const Patch& p : mesh.patches) {
    if (p.surface != surface) continue;
    bool straddles = false;
    for (int i = 1; i < 64 && !straddles; ++i) {
      const glm::dvec3 x = a + (b - a) * (i / 64.0);
      bool inside = true;
      for (int k = 0; k < p.vertex_count && inside; ++k) {
        const glm::dvec3& u = mesh.positions[static_cast<std::size_t>(p.vertices[static_cast<std::size_t>(k)])];
        const glm::dvec3& w =
            mesh.positions[static_cast<std::size_t>(p.vertices[static_cast<std::size_t>((k + 1) % p.vertex_count)])];
        inside = glm::dot(glm::cross(w - u, x - u), p.normal) > 1e-9 * glm::length(w - u);
      }
      straddles = inside;
    }
    count += straddles;
  }
  return count;
}

// The smallest width of a convex patch: over its edges, the farthest corner from that edge's line.
double patch_width(const PatchMesh& mesh, const Patch& p) {
  double width = std::numeric_limits<double>::infinity();
  for (int k = 0; k < p.vertex_count; ++k) {
    const glm::dvec3& u = mesh.positions[static_cast<std::size_t>(p.vertices[static_cast<std::size_t>(k)])];
    const glm::dvec3& w =
        mesh.positions[static_cast<std::size_t>(p.vertices[static_cast<std::size_t>((k + 1) % p.vertex_count)])];
    if (glm::length(w - u) < 1e-12) continue;
    double farthest = 0.0;
    for (int j = 0; j < p.vertex_count; ++j)
      farthest = std::max(farthest, glm::length(glm::cross(
                                        glm::normalize(w - u),
                                        mesh.positions[static_cast<std::size_t>(p.vertices[static_cast<std::size_t>(j)])] - u)));
    width = std::min(width, farthest);
  }
  return width;
}

TEST(ContactLines, TurnedBoxSplitsTheFloorAlongItsFootprintAndNoFurther) {
  Builder b;
  const int floor = floor_of(b);
  // Turned by 30°, as the Cornell box's blocks are (by 17°).
  const std::vector<glm::dvec3> corners = turned_box(b, "side", 2.0, 2.0, 1.0, 0.5235987755982988);
  const PatchMesh mesh = mesh_scene(b.scene, {.patch_size = 1.0, .min_pieces_across = 0});
  for (std::size_t k = 0; k < 4; ++k) EXPECT_EQ(patches_straddling(mesh, floor, corners[k], corners[(k + 1) % 4]), 0) << k;
  // Each side cuts the pieces it runs through, no more: the last one cut (3 → 0) lies between the
  // earlier cuts through corners 3 and 0, so the floor beyond them, on its line, is not cut.
  const glm::dvec3 d = corners[0] - corners[3];
  EXPECT_GT(patches_straddling(mesh, floor, corners[0] + 0.05 * d, corners[0] + 1.0 * d), 0);
  EXPECT_GT(patches_straddling(mesh, floor, corners[3] - 1.0 * d, corners[3] - 0.05 * d), 0);
  EXPECT_NEAR(patch_area(mesh, floor), 16.0, 1e-12);
  expect_well_formed(b.scene, mesh);
}

// Two boxes turned opposite ways, as the Cornell box's two blocks are (by 16.6° and −17.2°): whole
// lines through their eight sides would cross each other all over the floor, some near a corner
// of the other box (the Cornell floor had 12 patches without a texel). Cut along the sides only, no floor patch is thinner than a
// lightmap texel at the atlas's default density (4 texels per patch side: lightmap/atlas.h), so every one holds a texel centre.
TEST(ContactLines, TwoTurnedBoxesLeaveNoPatchThinnerThanATexel) {
  Builder b;
  const int floor = floor_of(b);
  turned_box(b, "short", 1.2, 1.3, 0.9, 0.2897);
  turned_box(b, "tall", 2.8, 2.6, 0.9, -0.3002);
  const double patch_size = 0.25;
  const PatchMesh mesh = mesh_scene(b.scene, {.patch_size = patch_size, .min_pieces_across = 0});
  double thinnest = std::numeric_limits<double>::infinity();
  for (const Patch& p : mesh.patches)
    if (p.surface == floor) thinnest = std::min(thinnest, patch_width(mesh, p));
  EXPECT_GE(thinnest, patch_size / 4.0);
  EXPECT_NEAR(patch_area(mesh, floor), 16.0, 1e-12);
  expect_well_formed(b.scene, mesh);
}

// scene/surface_size.h: a 0.4 m box in a 4 m scene at a 1.5 m patch size still gets 4 × 4 on its
// top, the floor keeps its own (its longest side / 4 = 1 m is the finer).
TEST(SurfaceSize, SmallObjectGetsPatchesOfItsOwnScale) {
  Builder b;
  const int floor = floor_of(b);
  b.box("box", {1.0, 0.0, 1.0}, {1.4, 0.4, 1.4}, false, false);
  // Asked for: per-surface sizing is off by default (MeshOptions::min_pieces_across).
  const PatchMesh mesh = mesh_scene(b.scene, {.patch_size = 1.5, .contact_grading = 0.0, .min_pieces_across = kMinPiecesAcross});
  EXPECT_EQ(patches_of(mesh, floor + 1), 16);  // box_top
  // x and z: 0–1 | 1–1.4 | 1.4–4 at 1 m → 1 + 1 + 3.
  EXPECT_EQ(patches_of(mesh, floor), 25);
  EXPECT_NEAR(surface_patch_size({{0, 0, 0}, {0.4, 0.4, 0}}, 1.5, 4), 0.1, 1e-15);
  EXPECT_EQ(surface_patch_size({{0, 0, 0}, {0.4, 0.4, 0}}, 1.5, 0), 1.5);
  expect_well_formed(b.scene, mesh);
}

TEST(ContactLines, SplitSharesEachNewPointBetweenNeighbours) {
  // Two quads side by side, one line across both: three new points, not four.
  SurfacePolygons pieces;
  pieces.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {0, 1, 0}};
  pieces.polygons = {{0, 1, 4, 5}, {1, 2, 3, 4}};
  const PlaneFrame frame = PlaneFrame::from({0, 0, 0}, {0, 0, 1});
  const glm::dvec2 n = glm::normalize(frame.project(glm::dvec3(0, 1, 0)));
  const SurfacePolygons split = split_along(pieces, {{n, glm::dot(n, frame.project(glm::dvec3(0, 0.4, 0)))}}, frame, 1e-9);
  EXPECT_EQ(split.polygons.size(), 4u);
  EXPECT_EQ(split.positions.size(), 9u);
  ASSERT_TRUE(pieces_as_quads(split, {0, 0, 1}).has_value());
}

// scene/delaunay_flip.h: a kite cut along its long diagonal gets the short one (the far corner
// lies inside the other triangle's circumcircle); a triangle alone stays.
TEST(DelaunayFlip, KiteTakesItsShortDiagonal) {
  const std::vector<glm::dvec2> points{{0, 0}, {2, -0.5}, {4, 0}, {2, 0.5}};
  const auto flipped = flip_to_delaunay(points, {{0, 1, 2}, {0, 2, 3}});
  ASSERT_EQ(flipped.size(), 2u);
  for (const auto& t : flipped) {
    EXPECT_TRUE(std::find(t.begin(), t.end(), 1) != t.end() && std::find(t.begin(), t.end(), 3) != t.end());
    EXPECT_FALSE(std::find(t.begin(), t.end(), 0) != t.end() && std::find(t.begin(), t.end(), 2) != t.end());
  }
  // Fixed (a contact), the long diagonal stays.
  const auto kept = flip_to_delaunay(points, {{0, 1, 2}, {0, 2, 3}},
                                     [](int a, int b) { return std::min(a, b) == 0 && std::max(a, b) == 2; });
  EXPECT_EQ(kept, (std::vector<std::array<int, 3>>{{0, 1, 2}, {0, 2, 3}}));
}

}  // namespace
}  // namespace radbake::scene
