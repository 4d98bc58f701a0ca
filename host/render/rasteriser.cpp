#include "render/rasteriser.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

namespace radbake::render {

namespace {

// A vertex in the camera's frame: x right, y up, depth along the view direction (> 0 in front).
struct CameraVertex {
  glm::dvec3 at{0.0};  // x, y, depth
  glm::dvec3 colour{0.0};
};

// A vertex on screen: pixel coordinates, 1/depth, and colour/depth, which are linear on screen.
struct ScreenVertex {
  glm::dvec2 xy{0.0};
  double inv_depth = 0.0;
  glm::dvec3 colour_over_depth{0.0};
};

// The part of a polygon at depth ≥ near (Sutherland–Hodgman on one plane), colours interpolated
// with it: linear in the camera's frame, which is where they are linear.
void clip_to_near(const std::vector<CameraVertex>& in, double near, std::vector<CameraVertex>& out) {
  out.clear();
  for (std::size_t k = 0; k < in.size(); ++k) {
    const CameraVertex& a = in[k];
    const CameraVertex& b = in[(k + 1) % in.size()];
    const bool a_in = a.at.z >= near, b_in = b.at.z >= near;
    if (a_in) out.push_back(a);
    if (a_in != b_in) {
      const double t = (near - a.at.z) / (b.at.z - a.at.z);
      out.push_back({a.at + t * (b.at - a.at), a.colour + t * (b.colour - a.colour)});
    }
  }
}

class Raster {
 public:
  explicit Raster(const RenderOptions& options)
      : image_(options.width, options.height),
        depth_(static_cast<std::size_t>(options.width) * static_cast<std::size_t>(options.height),
               std::numeric_limits<double>::infinity()) {
    for (int y = 0; y < options.height; ++y)
      for (int x = 0; x < options.width; ++x) image_.set(x, y, options.background);
  }

  // One screen triangle, either winding.
  void draw(ScreenVertex a, ScreenVertex b, ScreenVertex c) {
    double area2 = edge(a.xy, b.xy, c.xy);
    if (area2 == 0.0) return;
    if (area2 < 0.0) std::swap(b, c), area2 = -area2;
    const double min_x = std::min({a.xy.x, b.xy.x, c.xy.x}), max_x = std::max({a.xy.x, b.xy.x, c.xy.x});
    const double min_y = std::min({a.xy.y, b.xy.y, c.xy.y}), max_y = std::max({a.xy.y, b.xy.y, c.xy.y});
    const int x0 = std::max(0, static_cast<int>(std::ceil(min_x - 0.5)));
    const int x1 = std::min(image_.width - 1, static_cast<int>(std::floor(max_x - 0.5)));
    const int y0 = std::max(0, static_cast<int>(std::ceil(min_y - 0.5)));
    const int y1 = std::min(image_.height - 1, static_cast<int>(std::floor(max_y - 0.5)));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const glm::dvec2 p{x + 0.5, y + 0.5};
        const double wa = edge(b.xy, c.xy, p), wb = edge(c.xy, a.xy, p), wc = edge(a.xy, b.xy, p);
        if (!covers(wa, b.xy, c.xy) || !covers(wb, c.xy, a.xy) || !covers(wc, a.xy, b.xy)) continue;
        const double la = wa / area2, lb = wb / area2, lc = wc / area2;
        const double inv_depth = la * a.inv_depth + lb * b.inv_depth + lc * c.inv_depth;
        const double depth = 1.0 / inv_depth;
        double& stored =
            depth_[static_cast<std::size_t>(y) * static_cast<std::size_t>(image_.width) + static_cast<std::size_t>(x)];
        if (!(depth < stored)) continue;
        stored = depth;
        const glm::dvec3 colour = (la * a.colour_over_depth + lb * b.colour_over_depth + lc * c.colour_over_depth) * depth;
        image_.set(x, y, glm::vec3(colour));
      }
  }

  image::LinearImage take() { return std::move(image_); }

 private:
  // Twice the signed area of (a, b, p); > 0 when p is on the inner side of a positively wound triangle's edge a→b.
  static double edge(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& p) {
    return (p.x - a.x) * (b.y - a.y) - (p.y - a.y) * (b.x - a.x);
  }
  // Inside, or on the edge and the edge runs the one way of the two that a shared edge can: the two
  // triangles meeting there see it in opposite directions, so exactly one of them takes the pixel.
  static bool covers(double w, const glm::dvec2& a, const glm::dvec2& b) {
    if (w != 0.0) return w > 0.0;
    const glm::dvec2 d = b - a;
    return d.y > 0.0 || (d.y == 0.0 && d.x < 0.0);
  }

  image::LinearImage image_;
  std::vector<double> depth_;
};

}  // namespace

image::LinearImage render_view(const scene::PatchMesh& mesh, const std::vector<ViewTriangle>& triangles,
                               const std::vector<glm::dvec3>& vertex_values, const ViewCamera& camera,
                               const RenderOptions& options) {
  if (vertex_values.size() != mesh.positions.size())
    throw std::invalid_argument("view: " + std::to_string(vertex_values.size()) + " vertex values for a mesh of " +
                                std::to_string(mesh.positions.size()) + " positions");
  if (options.width < 1 || options.width > 16384 || options.height < 1 || options.height > 16384)
    throw std::invalid_argument("view: image size " + std::to_string(options.width) + " x " + std::to_string(options.height) +
                                " is outside 1..16384");
  validate(camera);

  const glm::dvec3 forward = glm::normalize(camera.target - camera.eye);
  const glm::dvec3 right = glm::normalize(glm::cross(forward, camera.up));
  const glm::dvec3 up = glm::cross(right, forward);
  const double tan_v = std::tan(camera.vertical_fov_degrees * std::acos(-1.0) / 360.0);
  const double tan_h = tan_v * options.width / options.height;
  const double near = 1e-4 * view_extent(mesh);
  auto to_camera = [&](const glm::dvec3& p) {
    const glm::dvec3 d = p - camera.eye;
    return glm::dvec3{glm::dot(d, right), glm::dot(d, up), glm::dot(d, forward)};
  };
  auto to_screen = [&](const CameraVertex& v) {
    const double inv_depth = 1.0 / v.at.z;
    return ScreenVertex{
        {0.5 * options.width * (1.0 + v.at.x * inv_depth / tan_h), 0.5 * options.height * (1.0 - v.at.y * inv_depth / tan_v)},
        inv_depth,
        v.colour * inv_depth};
  };

  Raster raster(options);
  std::vector<CameraVertex> polygon, clipped;
  std::vector<ScreenVertex> screen;
  for (const ViewTriangle& t : triangles) {
    const glm::dvec3& p0 = mesh.positions[static_cast<std::size_t>(t.vertices[0])];
    const bool front = glm::dot(t.normal, camera.eye - p0) > 0.0;
    polygon.clear();
    for (int v : t.vertices) {
      const glm::dvec3 colour = t.occluder ? glm::dvec3(options.occluder)
                                : front    ? vertex_values[static_cast<std::size_t>(v)]
                                           : glm::dvec3(options.back_face);
      polygon.push_back({to_camera(mesh.positions[static_cast<std::size_t>(v)]), colour});
    }
    clip_to_near(polygon, near, clipped);
    if (clipped.size() < 3) continue;
    screen.clear();
    for (const CameraVertex& v : clipped) screen.push_back(to_screen(v));
    for (std::size_t k = 1; k + 1 < screen.size(); ++k) raster.draw(screen[0], screen[k], screen[k + 1]);
  }
  return raster.take();
}

}  // namespace radbake::render
