#include "render/choose_camera.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/geometric.hpp>

#include "render/camera_placement.h"

namespace radbake::render {

namespace {

constexpr double kDefaultFovDegrees = 40.0;
constexpr double kInsideFovDegrees = 90.0;

struct Side {
  int axis;     // 0 x, 1 y, 2 z
  double sign;  // +1: the max side, −1: the min side
  const char* name;
};
// In the order ties are broken.
constexpr std::array<Side, 6> kSides = {{{2, 1, "+z"}, {2, -1, "-z"}, {0, 1, "+x"}, {0, -1, "-x"}, {1, 1, "+y"}, {1, -1, "-y"}}};

double tan_half_degrees(double degrees) { return std::tan(degrees * std::acos(-1.0) / 360.0); }

}  // namespace

ChosenCamera default_camera(const scene::PatchMesh& mesh, const std::vector<ViewTriangle>& triangles, double aspect_ratio) {
  const scene::Bounds bounds = view_bounds(mesh);
  const glm::dvec3 centre = 0.5 * (bounds.min + bounds.max);
  const glm::dvec3 half = 0.5 * (bounds.max - bounds.min);
  const double tolerance = 1e-3 * view_extent(mesh);

  // How much of each side is closed by triangles in its plane facing inwards.
  std::array<double, 6> closed{};
  for (std::size_t s = 0; s < kSides.size(); ++s) {
    const Side& side = kSides[s];
    const int a = side.axis, b = (a + 1) % 3, c = (a + 2) % 3;
    const double plane = side.sign > 0 ? bounds.max[a] : bounds.min[a];
    const double side_area = 4.0 * half[b] * half[c];
    if (side_area <= 0.0) {
      closed[s] = 1.0;  // a flat box's edge-on side: nothing to see through it
      continue;
    }
    double area = 0.0;
    for (const ViewTriangle& t : triangles) {
      if (t.normal[a] * side.sign >= 0.0) continue;  // facing out of the box, or across the plane
      const glm::dvec3& p0 = mesh.positions[static_cast<std::size_t>(t.vertices[0])];
      const glm::dvec3& p1 = mesh.positions[static_cast<std::size_t>(t.vertices[1])];
      const glm::dvec3& p2 = mesh.positions[static_cast<std::size_t>(t.vertices[2])];
      if (std::abs(p0[a] - plane) > tolerance || std::abs(p1[a] - plane) > tolerance || std::abs(p2[a] - plane) > tolerance)
        continue;
      area += 0.5 * glm::length(glm::cross(p1 - p0, p2 - p0));
    }
    closed[s] = area / side_area;
  }

  std::size_t best = 0;
  for (std::size_t s = 1; s < kSides.size(); ++s)
    if (closed[s] < closed[best] - 0.01) best = s;

  if (closed[best] >= 0.5) {
    return {{centre, centre + glm::dvec3(0.0, 0.0, -1.0), {0.0, 1.0, 0.0}, kInsideFovDegrees},
            "default: from inside (every side of the scene's box is at least half closed)"};
  }

  const Side& side = kSides[best];
  glm::dvec3 outward(0.0);
  outward[side.axis] = side.sign;
  glm::dvec3 up{0.0, 1.0, 0.0};
  if (side.axis == 1) up = {0.0, 0.0, -side.sign};
  const glm::dvec3 forward = -outward;
  const glm::dvec3 right = glm::cross(forward, up);
  // Half the box across the image and up it (right and up are axis directions).
  const double half_across = std::abs(glm::dot(half, right));
  const double half_up = std::abs(glm::dot(half, up));
  const double tan_v = tan_half_degrees(kDefaultFovDegrees);
  const double distance = 1.05 * std::max(half_across / (tan_v * aspect_ratio), half_up / tan_v);
  const glm::dvec3 side_centre = centre + outward * half[side.axis];
  return {{side_centre + outward * distance, centre, up, kDefaultFovDegrees},
          std::string("default: from outside the open ") + side.name + " side"};
}

ChosenCamera choose_camera(const scene::Scene& scene, const scene::PatchMesh& mesh, const std::vector<ViewTriangle>& triangles,
                           std::optional<std::string_view> camera_text, double aspect_ratio) {
  ChosenCamera chosen;
  if (camera_text) {
    chosen = {parse_camera(*camera_text), "--camera"};
  } else if (scene.camera && scene.camera->vertical_fov_radians > 0.0) {
    const scene::Camera& c = *scene.camera;
    chosen = {{c.position, c.position + c.direction * view_extent(mesh), c.up, c.vertical_fov_radians * 180.0 / std::acos(-1.0)},
              "the scene's camera '" + c.name + "'"};
    validate(chosen.camera);
  } else {
    chosen = default_camera(mesh, triangles, aspect_ratio);
    if (scene.camera)
      chosen.description += " (the scene's camera '" + scene.camera->name + "' is orthographic, which the view does not draw)";
  }
  check_camera_placement(scene, mesh, triangles, chosen.camera);
  return chosen;
}

}  // namespace radbake::render
