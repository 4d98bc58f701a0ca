// The conservative test that decides which pairs of patches need rays: could any triangle, of an
// occluder or of another patch, block a segment between the two?
//
// Every segment between inner points of two non-coplanar convex polygons P and Q runs through the
// open interior of their convex hull (a segment point on a face of the hull would put both ends,
// hence both polygons, in that face's plane), and only its part in front of both planes matters.
// So a triangle can block only if it reaches into all of:
//   - the open bounding box of P ∪ Q,
//   - the open half-space in front of P's plane, and that in front of Q's plane,
//   - both open sides of its own plane must hold a vertex of P ∪ Q (else the hull lies on one side);
// each tested with a tolerance, so that a wall the pair touches (a neighbour along an edge, the
// floor under a floor patch, the walls of a convex room) never counts. A triangle passing all of
// them may still miss every segment: it then costs rays, never a wrong factor.
//
// Triangles sit in a bounding volume hierarchy whose boxes take the same box and half-space tests,
// so a query visits only the nodes near the pair. Coplanar triangles (a wall cut into patches, a
// block's face) are grouped first: each group is a subtree (median splits on the longest axis)
// whose root holds the group's plane, and the last test then drops the whole group at once; a tree
// of the same kind over the groups sits on top. So in an empty convex room (the open Cornell shell),
// where every wall has the whole room on one side, a pair's query ends after a few nodes, finding
// nothing.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "formfactor/exact/polygon_plane.h"
#include "formfactor/patch_geometry.h"

namespace radbake::formfactor::high {

// A triangle that may block a pair, as the index found it, and the patch it is part of (−1: an occluder).
struct BlockerTriangle {
  std::array<glm::dvec3, 3> corners;
  std::int32_t owner;
};

class BlockerIndex {
 public:
  // `tolerance`: the distance (scene units) within which a triangle counts as touching rather
  // than entering the pair's region.
  BlockerIndex(const FormFactorScene& scene, double tolerance);

  std::size_t group_count() const { return groups_.size(); }

  // True when some triangle not of patch i or patch j passes every test above for the polygons
  // `pi` and `pj` (the patches i and j, vertices as in the scene) with planes `plane_i`, `plane_j`.
  bool may_block(std::span<const glm::dvec3> pi, const exact::Plane& plane_i, int i, std::span<const glm::dvec3> pj,
                 const exact::Plane& plane_j, int j) const;

  // Every triangle for which may_block() would answer true (each passing every test above), into
  // `out` (replaced, its capacity reused): what the exact shadow clipping projects.
  void candidates(std::span<const glm::dvec3> pi, const exact::Plane& plane_i, int i, std::span<const glm::dvec3> pj,
                  const exact::Plane& plane_j, int j, std::vector<BlockerTriangle>& out) const;

  std::size_t triangle_count() const { return triangles_.size(); }

 private:
  struct Box {
    glm::dvec3 lo, hi;
  };
  struct Triangle {
    glm::dvec3 a, b, c;
    exact::Plane plane;  // a zero normal for a degenerate triangle
    Box box;
    std::int32_t owner;  // patch id, −1 for an occluder
  };
  struct Node {
    Box box;
    std::uint32_t first;  // leaf: first triangle; inner: the right child (the left is the next node)
    std::uint32_t count;  // triangles in a leaf, 0 for an inner node
    bool flat;            // every triangle below lies in `plane` (within the tolerance)
    exact::Plane plane;
  };
  struct Group {  // coplanar triangles, contiguous in triangles_
    std::uint32_t first, count;
    exact::Plane plane;
    Box box;
  };

  // The traversal behind may_block() and candidates(): calls found(t) for each triangle passing every
  // test, stopping (and returning true) at the first for which it returns true.
  template <typename Found>
  bool visit(std::span<const glm::dvec3> pi, const exact::Plane& plane_i, int i, std::span<const glm::dvec3> pj,
             const exact::Plane& plane_j, int j, Found&& found) const;

  // `vertices`: every patch and occluder vertex, for the test of supporting planes.
  void group_coplanar_triangles(double scale, const std::vector<glm::dvec3>& vertices);
  std::uint32_t build_groups(std::uint32_t first, std::uint32_t count);
  std::uint32_t build(std::uint32_t first, std::uint32_t count);

  std::vector<Triangle> triangles_;
  std::vector<Group> groups_;
  std::vector<Node> nodes_;
  double tolerance_;
};

}  // namespace radbake::formfactor::high
