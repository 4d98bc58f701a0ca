#include "formfactor/high/blocker_index.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <compare>
#include <map>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace radbake::formfactor::high {
namespace {

constexpr std::uint32_t kLeafTriangles = 4;
// Deep enough for any median-split tree of 2^32 triangles, with room to spare.
constexpr std::size_t kStackDepth = 64;

glm::dvec3 centroid(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) { return (a + b + c) / 3.0; }

// Planes are matched by their normal and offset rounded to this share (of 1 and of the scene's
// size); a plane whose values straddle a rounding step becomes two groups, which costs a node.
constexpr double kPlaneKeyStep = 1e-7;

// The test for planes every scene vertex is on one side of runs over groups × vertices; above this
// many it is skipped (a finely tessellated curved scene has a group per triangle, few of them
// supporting), which costs only speed.
constexpr double kMaxSupportChecks = 5e7;

struct PlaneKey {
  long long nx, ny, nz, offset;
  auto operator<=>(const PlaneKey&) const = default;
};

}  // namespace

BlockerIndex::BlockerIndex(const FormFactorScene& scene, double tolerance) : tolerance_(tolerance) {
  auto add = [&](const PatchPolygon& p, std::int32_t owner) {
    // Convex polygons fanned from vertex 0, as the ray caster's Embree scene has them.
    for (std::size_t k = 1; k + 1 < p.vertices.size(); ++k) {
      Triangle t{p.vertices[0], p.vertices[k], p.vertices[k + 1], {}, {}, owner};
      const std::array<glm::dvec3, 3> corners{t.a, t.b, t.c};
      t.plane = exact::polygon_plane(corners);
      t.box = {glm::min(t.a, glm::min(t.b, t.c)), glm::max(t.a, glm::max(t.b, t.c))};
      if (t.plane.normal != glm::dvec3(0.0)) triangles_.push_back(t);  // no area: blocks nothing
    }
  };
  for (std::size_t i = 0; i < scene.patches.size(); ++i) add(scene.patches[i], static_cast<std::int32_t>(i));
  for (const PatchPolygon& o : scene.occluders) add(o, -1);
  if (triangles_.empty()) return;
  std::vector<glm::dvec3> vertices;
  for (const auto* list : {&scene.patches, &scene.occluders})
    for (const PatchPolygon& p : *list) vertices.insert(vertices.end(), p.vertices.begin(), p.vertices.end());
  group_coplanar_triangles(scene_diagonal(scene), vertices);
  if (groups_.empty()) return;
  nodes_.reserve(2 * triangles_.size() / kLeafTriangles + 2 * groups_.size() + 1);
  build_groups(0, static_cast<std::uint32_t>(groups_.size()));
}

void BlockerIndex::group_coplanar_triangles(double scale, const std::vector<glm::dvec3>& vertices) {
  auto key_of = [scale](const exact::Plane& p) {
    auto step = [](double x) { return std::llround(x / kPlaneKeyStep); };
    return PlaneKey{step(p.normal.x), step(p.normal.y), step(p.normal.z), step(p.offset / scale)};
  };
  // Each triangle to the group of the first triangle with its key whose plane it lies in.
  std::map<PlaneKey, std::vector<std::uint32_t>> by_key;  // key → candidate groups
  std::vector<std::vector<std::uint32_t>> members;
  std::vector<exact::Plane> planes;
  for (std::uint32_t k = 0; k < triangles_.size(); ++k) {
    const Triangle& t = triangles_[k];
    std::vector<std::uint32_t>& candidates = by_key[key_of(t.plane)];
    auto lies_in = [&](const exact::Plane& p) {
      return std::abs(p.signed_distance(t.a)) <= tolerance_ && std::abs(p.signed_distance(t.b)) <= tolerance_ &&
             std::abs(p.signed_distance(t.c)) <= tolerance_;
    };
    const auto found = std::find_if(candidates.begin(), candidates.end(), [&](std::uint32_t g) { return lies_in(planes[g]); });
    if (found != candidates.end()) {
      members[*found].push_back(k);
      continue;
    }
    candidates.push_back(static_cast<std::uint32_t>(planes.size()));
    planes.push_back(t.plane);
    members.push_back({k});
  }
  const bool check_support = static_cast<double>(planes.size()) * static_cast<double>(vertices.size()) <= kMaxSupportChecks;
  auto supports_scene = [&](const exact::Plane& p) {
    bool above = false, below = false;
    for (const glm::dvec3& v : vertices) {
      const double d = p.signed_distance(v);
      above = above || d > tolerance_;
      below = below || d < -tolerance_;
      if (above && below) return false;
    }
    return true;
  };
  std::vector<Triangle> ordered;
  ordered.reserve(triangles_.size());
  for (std::size_t g = 0; g < members.size(); ++g) {
    if (check_support && supports_scene(planes[g])) continue;  // can split no pair
    Group group{static_cast<std::uint32_t>(ordered.size()), static_cast<std::uint32_t>(members[g].size()), planes[g],
                triangles_[members[g][0]].box};
    for (std::uint32_t k : members[g]) {
      ordered.push_back(triangles_[k]);
      group.box = {glm::min(group.box.lo, triangles_[k].box.lo), glm::max(group.box.hi, triangles_[k].box.hi)};
    }
    groups_.push_back(group);
  }
  triangles_ = std::move(ordered);
}

std::uint32_t BlockerIndex::build_groups(std::uint32_t first, std::uint32_t count) {
  if (count == 1) {  // a group's own tree, its root carrying the plane
    const Group& g = groups_[first];
    const std::uint32_t root = build(g.first, g.count);
    nodes_[root].flat = true;
    nodes_[root].plane = g.plane;
    return root;
  }
  const std::uint32_t index = static_cast<std::uint32_t>(nodes_.size());
  Box box = groups_[first].box;
  for (std::uint32_t k = first; k < first + count; ++k)
    box = {glm::min(box.lo, groups_[k].box.lo), glm::max(box.hi, groups_[k].box.hi)};
  nodes_.push_back({box, 0, 0, false, {}});
  const glm::dvec3 extent = box.hi - box.lo;
  const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : extent.y >= extent.z ? 1 : 2;
  const std::uint32_t half = count / 2;
  const auto begin = groups_.begin() + first;
  std::nth_element(begin, begin + half, begin + count, [axis](const Group& x, const Group& y) {
    return x.box.lo[axis] + x.box.hi[axis] < y.box.lo[axis] + y.box.hi[axis];
  });
  build_groups(first, half);  // the left child, at index + 1
  const std::uint32_t right = build_groups(first + half, count - half);
  nodes_[index].first = right;
  return index;
}

std::uint32_t BlockerIndex::build(std::uint32_t first, std::uint32_t count) {
  const std::uint32_t index = static_cast<std::uint32_t>(nodes_.size());
  Box box = triangles_[first].box;
  Box centres{centroid(triangles_[first].a, triangles_[first].b, triangles_[first].c), {}};
  centres.hi = centres.lo;
  for (std::uint32_t k = first; k < first + count; ++k) {
    const Triangle& t = triangles_[k];
    box = {glm::min(box.lo, t.box.lo), glm::max(box.hi, t.box.hi)};
    const glm::dvec3 c = centroid(t.a, t.b, t.c);
    centres = {glm::min(centres.lo, c), glm::max(centres.hi, c)};
  }
  nodes_.push_back({box, first, count, false, {}});
  const glm::dvec3 extent = centres.hi - centres.lo;
  const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : extent.y >= extent.z ? 1 : 2;
  if (count <= kLeafTriangles || extent[axis] <= 0.0) return index;  // a leaf

  const std::uint32_t half = count / 2;
  const auto begin = triangles_.begin() + first;
  std::nth_element(begin, begin + half, begin + count, [axis](const Triangle& x, const Triangle& y) {
    return x.a[axis] + x.b[axis] + x.c[axis] < y.a[axis] + y.b[axis] + y.c[axis];
  });
  build(first, half);  // the left child, at index + 1
  const std::uint32_t right = build(first + half, count - half);
  nodes_[index].first = right;
  nodes_[index].count = 0;
  return index;
}

bool BlockerIndex::may_block(std::span<const glm::dvec3> pi, const exact::Plane& plane_i, int i, std::span<const glm::dvec3> pj,
                             const exact::Plane& plane_j, int j) const {
  return visit(pi, plane_i, i, pj, plane_j, j, [](const Triangle&) { return true; });
}

void BlockerIndex::candidates(std::span<const glm::dvec3> pi, const exact::Plane& plane_i, int i, std::span<const glm::dvec3> pj,
                              const exact::Plane& plane_j, int j, std::vector<BlockerTriangle>& out) const {
  out.clear();
  visit(pi, plane_i, i, pj, plane_j, j, [&out](const Triangle& t) {
    out.push_back({{t.a, t.b, t.c}, t.owner});
    return false;
  });
}

template <typename Found>
bool BlockerIndex::visit(std::span<const glm::dvec3> pi, const exact::Plane& plane_i, int i, std::span<const glm::dvec3> pj,
                         const exact::Plane& plane_j, int j, Found&& found) const {
  if (nodes_.empty()) return false;
  const double tol = tolerance_;
  glm::dvec3 lo(pi[0]), hi(pi[0]);
  for (const auto* polygon : {&pi, &pj})
    for (const glm::dvec3& v : *polygon) {
      lo = glm::min(lo, v);
      hi = glm::max(hi, v);
    }
  // The pair's box shrunk by the tolerance: what a box or triangle must reach into.
  const glm::dvec3 inner_lo = lo + tol, inner_hi = hi - tol;
  auto enters_pair_box = [&](const Box& b) {
    for (int a = 0; a < 3; ++a)
      if (b.hi[a] <= inner_lo[a] || b.lo[a] >= inner_hi[a]) return false;
    return true;
  };
  // Some point of the box more than the tolerance in front of the plane.
  auto reaches_in_front = [&](const Box& b, const exact::Plane& p) {
    const glm::dvec3 centre = 0.5 * (b.lo + b.hi), half = 0.5 * (b.hi - b.lo);
    return p.signed_distance(centre) + glm::dot(glm::abs(p.normal), half) > tol;
  };
  auto enters = [&](const Box& b) { return enters_pair_box(b) && reaches_in_front(b, plane_i) && reaches_in_front(b, plane_j); };
  auto vertex_in_front = [&](const Triangle& t, const exact::Plane& p) {
    return p.signed_distance(t.a) > tol || p.signed_distance(t.b) > tol || p.signed_distance(t.c) > tol;
  };
  // The pair's vertices on both open sides of a plane (a triangle's, or a group's).
  auto splits_pair = [&](const exact::Plane& plane) {
    bool above = false, below = false;
    for (const auto* polygon : {&pi, &pj})
      for (const glm::dvec3& v : *polygon) {
        const double d = plane.signed_distance(v);
        above = above || d > tol;
        below = below || d < -tol;
      }
    return above && below;
  };

  std::array<std::uint32_t, kStackDepth> stack;
  std::size_t depth = 0;
  stack[depth++] = 0;
  while (depth > 0) {
    const Node& node = nodes_[stack[--depth]];
    if (!enters(node.box) || (node.flat && !splits_pair(node.plane))) continue;
    if (node.count == 0) {
      const std::uint32_t self = static_cast<std::uint32_t>(&node - nodes_.data());
      stack[depth++] = node.first;
      stack[depth++] = self + 1;
      continue;
    }
    for (std::uint32_t k = node.first; k < node.first + node.count; ++k) {
      const Triangle& t = triangles_[k];
      if (t.owner == i || t.owner == j) continue;
      if (!enters_pair_box(t.box) || !vertex_in_front(t, plane_i) || !vertex_in_front(t, plane_j)) continue;
      if (splits_pair(t.plane) && found(t)) return true;
    }
  }
  return false;
}

}  // namespace radbake::formfactor::high
