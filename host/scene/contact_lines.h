// Contacts: where other geometry touches a surface (a box standing on a floor, a cabinet against a
// wall, a shelf fixed in a wall), found geometrically, and the surface's polygons split along them
// before they are cut into patches, so no patch straddles a contact. A patch that straddles one
// averages the lit side with the shadowed side: light leaks under the box, the wall below a shelf
// brightens the shelf's underside (issue 16). Internal to radbake_scene.
//
// A contact is an edge of another surface's face (solved or occluder) whose two ends lie within
// `tolerance` of the surface's plane and which runs through the inside of one of its polygons,
// not only along their edges (the edge where a wall meets the floor is the floor's boundary: no
// cut). Coplanar faces count the same way: their edges lie in the plane.
//
// How far a cut runs. Where every contact is parallel to the surface's sides (a cabinet against a
// wall, a box square to the floor), each is extended to a whole line across the surface, as the
// reference meshes do (scenes/make_rooms.py): rectangles stay rectangles the quad grid can cut,
// vertex to vertex. Where one is at an angle (the Cornell box's turned blocks), whole lines would
// cross each other all over the surface, two nearly parallel ones a long thin wedge apart, and leave
// slivers thinner than a lightmap texel; there each contact cuts only the pieces it runs through
// (a convex piece is cut by the whole chord, so both halves stay convex), which stops it at the
// first earlier cut or the surface's boundary, and a neighbour across a cut edge gets the new
// point as a vertex (no T-junction). The pieces are then triangles for the mesher.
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
  bool standing = false;  // some of its contacts are ContactSegment::standing
};

// Convex polygons of one surface (its quads or triangles), counter-clockwise, into `positions`.
struct SurfacePolygons {
  std::vector<glm::dvec3> positions;
  std::vector<std::vector<int>> polygons;
  // The contacts cut along their segments only (below), ends in scene coordinates: the triangles
  // are flipped for quality (scene/delaunay_flip.h) but never across these. Empty otherwise.
  std::vector<std::array<glm::dvec3, 2>> contacts;
};

// A contact: the edge a → b of the touching face, in a surface's plane frame.
struct ContactSegment {
  glm::dvec2 a{0.0};
  glm::dvec2 b{0.0};
  // The touching face leaves the plane (a cabinet's side, a leg), so it shades the surface beside
  // the contact; a face lying in the plane (a light in the ceiling, a rug) does not.
  bool standing = false;
};

// The contacts of scene.surfaces[surface], whose convex polygons are `pieces` in the plane of
// `frame`; an edge given by two faces once. Scene units.
std::vector<ContactSegment> contact_segments(const Scene& scene, int surface, const SurfacePolygons& pieces,
                                             const PlaneFrame& frame, double tolerance);

// The lines through `segments`, each line once (within the tolerance).
std::vector<ContactLine> lines_of(const std::vector<ContactSegment>& segments, double tolerance);

// Lines parallel to each standing one of `lines`, `step` to either side, that cross the inside of `pieces` and
// lie at least step / 2 from every contact line and every line already chosen (the lines taken in
// order of direction and offset, so two contacts closer than a step share their graded lines): the first row of
// patches beside a contact is `step` wide, not a whole patch. Radiosity changes fastest next to a
// contact (the floor darkens toward a table leg's foot, the wall toward a shelf's underside) and a
// receiver beside it (the leg, the shelf) sees that strip under the largest form factors, so a
// patch-wide strip there biases the receiver's mean by percents (issue 16's legs: +2 % at high).
// The reference meshes are graded the same way toward each cut (scenes/make_rooms.py).
std::vector<ContactLine> graded_lines(const std::vector<ContactLine>& lines, const SurfacePolygons& pieces,
                                      const PlaneFrame& frame, double step, double tolerance);

// Every polygon cut by every line: a vertex within `tolerance` of a line counts as on it (no
// sliver thinner than the tolerance), an edge crossing it gets one new point shared by both
// polygons on the edge. Convex polygons stay convex.
SurfacePolygons split_along(SurfacePolygons pieces, const std::vector<ContactLine>& lines, const PlaneFrame& frame,
                            double tolerance);

// Each segment in turn cuts the polygons it runs through (by their whole chord along its line),
// and only those; a polygon sharing a cut edge gets the new point as a vertex. Convex polygons
// stay convex (with collinear vertices where a neighbour was cut).
SurfacePolygons split_at_segments(SurfacePolygons pieces, const std::vector<ContactSegment>& segments, const PlaneFrame& frame,
                                  double tolerance);

// The mesher's entry: the pieces of scene.surfaces[surface] split along all its contacts (within
// `tolerance` of its plane, scene units): whole lines if that leaves quads, else segments (above).
// With whole lines and `grading` > 0, also along graded_lines(..., grading, ...) (segments: none).
// A non-planar surface is returned as it is.
SurfacePolygons split_at_contacts(const Scene& scene, int surface, SurfacePolygons pieces, double tolerance,
                                  double grading = 0.0);

// The pieces as quads when every one is a strictly convex quad (the grid's input), else empty.
std::optional<std::vector<std::array<int, 4>>> pieces_as_quads(const SurfacePolygons& pieces, const glm::dvec3& normal);

// The pieces as triangles (a triangle as it is, a larger polygon by ear clipping in its plane,
// flipped to Delaunay within the piece when the pieces have contacts).
TriangleMesh pieces_as_triangles(const SurfacePolygons& pieces, const glm::dvec3& normal);

// A surface's refined triangles, where its pieces have contacts: each vertex neither on the
// surface's boundary nor on a contact moved to the mean of its neighbours where that widens the
// narrowest triangle around it, then edges flipped to Delaunay but for those along a contact; four
// rounds. LEPP refinement keeps half the smallest angle of a piece, and a piece corner a few
// degrees wide (the Cornell floor's) leaves triangles too thin to hold a lightmap texel. Without
// contacts, the triangles as they are.
TriangleMesh smoothed_clear_of_contacts(TriangleMesh mesh, const SurfacePolygons& pieces, const glm::dvec3& normal,
                                        double tolerance);

// The patches of a surface's refined triangles: each triangle whose incircle is narrower than
// `min_inradius` merged with a neighbour across one of its edges into a strictly convex quad, the
// neighbour with the largest incircle first, never across an edge along a contact (both ends
// within `tolerance` of one) or with a triangle already merged. Where the pieces have contacts
// only (cut along segments): LEPP refinement keeps half the smallest angle of a piece, and a
// piece corner a few degrees wide (two blocks' corners 35 mm apart on the Cornell floor) leaves
// triangles too thin to hold a lightmap texel; elsewhere the triangles as they are.
std::vector<std::vector<int>> merge_slivers(const TriangleMesh& mesh, const SurfacePolygons& pieces, const glm::dvec3& normal,
                                            double tolerance, double min_inradius);

}  // namespace radbake::scene
