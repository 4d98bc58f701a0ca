// Contacts: where other geometry touches a surface (a box standing on a floor, a cabinet against a
// wall, a shelf fixed in a wall), found geometrically, and the surface's polygons split along them
// before they are cut into patches, so no patch straddles a contact. A patch that straddles one
// averages the lit side with the shadowed side: light leaks under the box, the wall below a shelf
// brightens the shelf's underside (issue 16). Internal to radbake_scene.
//
// A contact is an edge of another surface's face (solved or occluder) whose two ends lie within
// `tolerance` of the surface's plane and which runs through the inside of one of its polygons,
// not only along their edges (the edge where a wall meets the floor is the floor's boundary: no
// cut). Coplanar faces count the same way: their edges lie in the plane. Each contact is extended
// to a whole line across the surface, as the reference meshes do (scenes/make_rooms.py): a line
// cuts every polygon it crosses, so neighbours stay vertex to vertex and rectangles stay
// rectangles the quad grid can cut.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "scene/polygon.h"
#include "scene/scene.h"
#include "scene/triangle_refine.h"

namespace radbake::scene {

// A line in a surface's plane frame: the points p with dot(p, normal) = offset (normal unit).
struct ContactLine {
  glm::dvec2 normal{1.0, 0.0};
  double offset = 0.0;
};

// Convex polygons of one surface (its quads or triangles), counter-clockwise, into `positions`.
struct SurfacePolygons {
  std::vector<glm::dvec3> positions;
  std::vector<std::vector<int>> polygons;
};

// The contact lines of scene.surfaces[surface], whose convex polygons are `pieces` in the plane of
// `frame`; duplicates (within the tolerance) once. Scene units.
std::vector<ContactLine> contact_lines(const Scene& scene, int surface, const SurfacePolygons& pieces, const PlaneFrame& frame,
                                       double tolerance);

// Every polygon cut by every line: a vertex within `tolerance` of a line counts as on it (no
// sliver thinner than the tolerance), an edge crossing it gets one new point shared by both
// polygons on the edge. Convex polygons stay convex.
SurfacePolygons split_along(SurfacePolygons pieces, const std::vector<ContactLine>& lines, const PlaneFrame& frame,
                            double tolerance);

// The mesher's entry: the pieces of scene.surfaces[surface] split along all its contacts (within
// `tolerance` of its plane, scene units). A non-planar surface is returned as it is.
SurfacePolygons split_at_contacts(const Scene& scene, int surface, SurfacePolygons pieces, double tolerance);

// The pieces as quads when every one is a strictly convex quad (the grid's input), else empty.
std::optional<std::vector<std::array<int, 4>>> pieces_as_quads(const SurfacePolygons& pieces, const glm::dvec3& normal);

// The pieces as triangles (a triangle as it is, a larger polygon by ear clipping in its plane).
TriangleMesh pieces_as_triangles(const SurfacePolygons& pieces, const glm::dvec3& normal);

}  // namespace radbake::scene
