#include "scene/elements.h"

#include <map>
#include <stdexcept>
#include <string>
#include <utility>

#include <glm/geometric.hpp>

namespace radbake::scene {
namespace {

// Builds the element mesh's vertices: the patch mesh's own, then shared edge points, then each
// patch's interior points.
class VertexBuilder {
 public:
  VertexBuilder(const PatchMesh& patches, PatchMesh& out, int k) : in_(patches), out_(out), k_(k) {
    out_.positions = patches.positions;
    out_.vertex_surface = patches.vertex_surface;
  }

  // Point t/k along the edge a → b, 0 < t < k, the same vertex whichever direction is asked.
  int edge_point(int a, int b, int t) {
    if (t == 0) return a;
    if (t == k_) return b;
    const bool flip = a > b;
    const int lo = flip ? b : a, hi = flip ? a : b, s = flip ? k_ - t : t;
    auto [it, fresh] = edges_.try_emplace({lo, hi});
    if (fresh) {
      it->second.resize(static_cast<std::size_t>(k_) - 1);
      const glm::dvec3 p = position(lo), q = position(hi);
      for (int u = 1; u < k_; ++u)
        it->second[static_cast<std::size_t>(u) - 1] = add(p + (q - p) * (static_cast<double>(u) / k_), lo);
    }
    return it->second[static_cast<std::size_t>(s) - 1];
  }

  int add(const glm::dvec3& p, int like) {
    out_.positions.push_back(p);
    out_.vertex_surface.push_back(in_.vertex_surface[static_cast<std::size_t>(like)]);
    return static_cast<int>(out_.positions.size()) - 1;
  }
  glm::dvec3 position(int v) const { return out_.positions[static_cast<std::size_t>(v)]; }

 private:
  const PatchMesh& in_;
  PatchMesh& out_;
  int k_;
  std::map<std::pair<int, int>, std::vector<int>> edges_;
};

// The element with these corners (counter-clockwise, as the patch's), its area, centroid and
// normal as the mesher defines them (the patch's normal: the elements lie in its plane).
Patch element_of(const Patch& parent, const PatchMesh& out, std::initializer_list<int> corners) {
  Patch e;
  e.surface = parent.surface;
  e.material = parent.material;
  e.normal = parent.normal;
  e.textured_reflectance = parent.textured_reflectance;
  e.vertex_count = static_cast<int>(corners.size());
  int k = 0;
  for (int v : corners) e.vertices[static_cast<std::size_t>(k++)] = v;
  const auto p = [&](int i) { return out.positions[static_cast<std::size_t>(e.vertices[static_cast<std::size_t>(i)])]; };
  // Triangles of a fan from vertex 0: the area and the area centroid.
  glm::dvec3 weighted{0.0};
  double area = 0.0;
  for (int i = 1; i + 1 < e.vertex_count; ++i) {
    const double a = 0.5 * glm::length(glm::cross(p(i) - p(0), p(i + 1) - p(0)));
    area += a;
    weighted += a * (p(0) + p(i) + p(i + 1)) / 3.0;
  }
  e.area = area;
  e.centroid = area > 0 ? weighted / area : p(0);
  return e;
}

void subdivide_quad(const Patch& patch, int k, VertexBuilder& vb, PatchMesh& out) {
  const auto& v = patch.vertices;
  // grid[i][j]: the point at (i/k along v0→v1, j/k along v0→v3); edges from the shared edge points.
  std::vector<std::vector<int>> grid(static_cast<std::size_t>(k) + 1, std::vector<int>(static_cast<std::size_t>(k) + 1));
  for (int i = 0; i <= k; ++i) {
    grid[static_cast<std::size_t>(i)][0] = vb.edge_point(v[0], v[1], i);
    grid[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)] = vb.edge_point(v[3], v[2], i);
  }
  for (int j = 1; j < k; ++j) {
    grid[0][static_cast<std::size_t>(j)] = vb.edge_point(v[0], v[3], j);
    grid[static_cast<std::size_t>(k)][static_cast<std::size_t>(j)] = vb.edge_point(v[1], v[2], j);
  }
  for (int i = 1; i < k; ++i)
    for (int j = 1; j < k; ++j) {
      const glm::dvec3 bottom = vb.position(grid[static_cast<std::size_t>(i)][0]);
      const glm::dvec3 top = vb.position(grid[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)]);
      grid[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] = vb.add(
          bottom + (top - bottom) * (static_cast<double>(j) / k), v[0]);
    }
  for (int j = 0; j < k; ++j)
    for (int i = 0; i < k; ++i) {
      const auto g = [&](int a, int b) { return grid[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)]; };
      out.patches.push_back(element_of(patch, out, {g(i, j), g(i + 1, j), g(i + 1, j + 1), g(i, j + 1)}));
    }
}

// Barycentric grid: row r (from edge v0→v1 towards v2) holds k − r + 1 points.
void subdivide_triangle(const Patch& patch, int k, VertexBuilder& vb, PatchMesh& out) {
  const auto& v = patch.vertices;
  std::vector<std::vector<int>> row(static_cast<std::size_t>(k) + 1);
  for (int r = 0; r <= k; ++r) {
    auto& points = row[static_cast<std::size_t>(r)];
    const int count = k - r + 1;
    points.resize(static_cast<std::size_t>(count));
    points.front() = vb.edge_point(v[0], v[2], r);
    points.back() = vb.edge_point(v[1], v[2], r);
    if (r == 0)
      for (int i = 1; i < count - 1; ++i) points[static_cast<std::size_t>(i)] = vb.edge_point(v[0], v[1], i);
    else
      for (int i = 1; i < count - 1; ++i) {
        const glm::dvec3 a = vb.position(points.front()), b = vb.position(points.back());
        points[static_cast<std::size_t>(i)] = vb.add(a + (b - a) * (static_cast<double>(i) / (count - 1)), v[0]);
      }
  }
  for (int r = 0; r < k; ++r) {
    const auto& lo = row[static_cast<std::size_t>(r)];
    const auto& hi = row[static_cast<std::size_t>(r) + 1];
    for (int i = 0; i + 1 < static_cast<int>(lo.size()); ++i) {
      const auto s = static_cast<std::size_t>(i);
      out.patches.push_back(element_of(patch, out, {lo[s], lo[s + 1], hi[s]}));
      if (s + 1 < hi.size()) out.patches.push_back(element_of(patch, out, {lo[s + 1], hi[s + 1], hi[s]}));
    }
  }
}

}  // namespace

ElementMesh subdivide_patches(const PatchMesh& patches, int per_side) {
  if (per_side < 1 || per_side > kMaxElementsPerSide)
    throw std::invalid_argument("elements per patch side must be 1.." + std::to_string(kMaxElementsPerSide) + ", not " +
                                std::to_string(per_side));
  ElementMesh e;
  e.per_side = per_side;
  PatchMesh& out = e.mesh;
  out.patch_size = patches.patch_size / per_side;
  out.occluder_surfaces = patches.occluder_surfaces;
  out.occluder_faces = patches.occluder_faces;
  out.grey = patches.grey;
  VertexBuilder vb(patches, out, per_side);
  const std::size_t per_patch = static_cast<std::size_t>(per_side) * static_cast<std::size_t>(per_side);
  out.patches.reserve(patches.patches.size() * per_patch);
  e.parent.reserve(patches.patches.size() * per_patch);
  for (std::size_t p = 0; p < patches.patches.size(); ++p) {
    const Patch& patch = patches.patches[p];
    if (patch.vertex_count == 4) subdivide_quad(patch, per_side, vb, out);
    else if (patch.vertex_count == 3) subdivide_triangle(patch, per_side, vb, out);
    else throw std::invalid_argument("patch " + std::to_string(p) + " has " + std::to_string(patch.vertex_count) + " vertices");
    e.parent.resize(out.patches.size(), static_cast<int>(p));
  }
  return e;
}

}  // namespace radbake::scene
