// Scan conversion: coverage by pixel centres with a half-open rule, so that polygons tiling the
// window cover every pixel exactly once whatever the order they are drawn in, and the nearest
// polygon wins.
#include "formfactor/hemicube/face_raster.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include <glm/geometric.hpp>

namespace radbake::formfactor::hemicube {
namespace {

using Polygon = std::vector<glm::dvec3>;

// The plane (normal, offset) through a polygon given in face coordinates.
void plane_of(const Polygon& p, glm::dvec3& normal, double& offset) {
  normal = glm::normalize(glm::cross(p[1] - p[0], p[2] - p[0]));
  offset = glm::dot(normal, p[0]);
}

void draw(FaceBuffer& b, const Polygon& p, std::int32_t id) {
  glm::dvec3 n;
  double d;
  plane_of(p, n, d);
  b.draw(p, n, d, id);
}

int count(const FaceBuffer& b, std::int32_t id) {
  int c = 0;
  for (std::int32_t item : b.items()) c += item == id;
  return c;
}

TEST(FaceRaster, PolygonBeyondTheWindowCoversEveryPixel) {
  FaceBuffer b(16, 8, 0.0);
  draw(b, {{-5, -5, 1}, {5, -5, 1}, {5, 5, 1}, {-5, 5, 1}}, 7);
  EXPECT_EQ(count(b, 7), 16 * 8);
}

TEST(FaceRaster, TrianglesFanningTheWindowCoverEachPixelExactlyOnce) {
  // Random fans of triangles around a random inner point tile the top face: no pixel is left
  // uncovered (a gap) and, drawn at equal depth, the first one drawn cannot steal pixels from the
  // second along their shared edge (the half-open rule gives each centre to one of them).
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-0.9, 0.9);
  for (int trial = 0; trial < 50; ++trial) {
    const glm::dvec3 c{u(rng), u(rng), 1.0};
    const Polygon ring = {{-1, -1, 1}, {u(rng), -1, 1}, {1, -1, 1}, {1, u(rng), 1},
                          {1, 1, 1},   {u(rng), 1, 1},  {-1, 1, 1}, {-1, u(rng), 1}};
    std::vector<int> forward;  // pixels per triangle when drawn in ring order
    for (bool reverse : {false, true}) {
      FaceBuffer b(32, 32, -1.0);
      std::vector<int> order(ring.size());
      for (std::size_t k = 0; k < ring.size(); ++k) order[k] = static_cast<int>(reverse ? ring.size() - 1 - k : k);
      for (int k : order) {
        const std::size_t at = static_cast<std::size_t>(k);
        draw(b, {c, ring[at], ring[(at + 1) % ring.size()]}, k);
      }
      EXPECT_EQ(count(b, kNoPatch), 0) << trial;
      // Same coverage whichever triangle came first.
      std::vector<int> per(ring.size());
      for (std::size_t k = 0; k < ring.size(); ++k) per[k] = count(b, static_cast<std::int32_t>(k));
      if (!reverse) forward = per;
      else EXPECT_EQ(per, forward) << trial;
    }
  }
}

TEST(FaceRaster, NearerPolygonWinsInEitherOrder) {
  const Polygon far = {{-2, -2, 2}, {2, -2, 2}, {2, 2, 2}, {-2, 2, 2}};                   // depth 2, covers the window
  const Polygon near = {{-0.5, -0.5, 1}, {0.5, -0.5, 1}, {0.5, 0.5, 1}, {-0.5, 0.5, 1}};  // depth 1, a quarter
  for (bool near_first : {false, true}) {
    FaceBuffer b(16, 16, -1.0);
    if (near_first) draw(b, near, 1);
    draw(b, far, 2);
    if (!near_first) draw(b, near, 1);
    EXPECT_EQ(count(b, 1), 8 * 8);
    EXPECT_EQ(count(b, 2), 16 * 16 - 8 * 8);
  }
}

TEST(FaceRaster, TiltedPlaneDepthIsExactAlongEachRay) {
  // A plane tilted so that it is nearer on the left: it hides a fronto-parallel square at depth 1
  // only where its own depth along the pixel's ray is below 1, i.e. left of x = 0.
  const Polygon tilted = {{-3, -3, 0.5}, {3, -3, 1.5}, {3, 3, 1.5}, {-3, 3, 0.5}};  // depth = 1 + x/6 at x
  const Polygon square = {{-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}};
  FaceBuffer b(16, 16, -1.0);
  draw(b, square, 1);
  draw(b, tilted, 2);
  // On the ray t·(x, y, 1) the tilted plane is at t = 1/(1 − x/6), below 1 exactly when x < 0.
  EXPECT_EQ(count(b, 2), 8 * 16);
  EXPECT_EQ(b.items()[0], 2);   // left column
  EXPECT_EQ(b.items()[15], 1);  // right column
}

TEST(FaceRaster, ClipToNearKeepsTheFrontPart) {
  const Polygon p = {{0, 0, -1}, {1, 0, 1}, {0, 1, 1}};
  std::vector<glm::dvec3> out;
  clip_to_near(p, 0.5, out);
  ASSERT_EQ(out.size(), 4u);
  for (const glm::dvec3& v : out) EXPECT_GE(v.z, 0.5);
  clip_to_near(p, 2.0, out);
  EXPECT_TRUE(out.empty());
}

}  // namespace
}  // namespace radbake::formfactor::hemicube
