#include "formfactor/hemicube/hemicube_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include <glm/geometric.hpp>

namespace radbake::formfactor::hemicube {
namespace {

// The near plane sits this far (relative to the scene) in front of the eye. Geometry closer than
// that is lost, a solid angle of order (near/distance)², and it keeps projected coordinates finite
// (at most 1e7 × the scene size, far inside double precision at any resolution).
constexpr double kRelativeNear = 1e-7;
// Polygons whose plane passes within this (relative) distance of the eye are seen edge-on: no area.
constexpr double kRelativePlaneTolerance = 1e-12;

}  // namespace

HemicubeRenderer::HemicubeRenderer(const FormFactorScene& scene, const DeltaFactors& deltas, double scale)
    : scene_(scene),
      deltas_(deltas),
      near_(kRelativeNear * scale),
      plane_tolerance_(kRelativePlaneTolerance * scale),
      faces_{FaceBuffer(deltas.resolution, deltas.resolution, -1.0), FaceBuffer(deltas.resolution, deltas.resolution / 2, 0.0),
             FaceBuffer(deltas.resolution, deltas.resolution / 2, 0.0), FaceBuffer(deltas.resolution, deltas.resolution / 2, 0.0),
             FaceBuffer(deltas.resolution, deltas.resolution / 2, 0.0)} {}

void HemicubeRenderer::draw_polygon(const Frame& frame, const PatchPolygon& polygon, std::int32_t id_if_front) {
  if (polygon.vertices.size() < 3) return;
  local_.clear();
  bool above = false;
  for (const glm::dvec3& p : polygon.vertices) {
    local_.push_back(frame.to_local(p));
    above = above || local_.back().z > plane_tolerance_;
  }
  if (!above) return;  // wholly behind or in the patch's tangent plane: the cube cannot see it

  // The plane n·x = d in local coordinates. The eye sees the polygon's front when it is on the
  // side the normal points to (d < 0, the eye at the local origin); a patch seen from behind
  // receives nothing from this patch's front but still hides what lies beyond it.
  const glm::dvec3 normal = frame.direction_to_local(polygon.normal);
  const double offset = glm::dot(normal, local_.front());
  if (std::fabs(offset) <= plane_tolerance_) return;  // edge-on
  const std::int32_t id = offset < 0.0 ? id_if_front : kNoPatch;

  for (std::size_t f = 0; f < kFaces.size(); ++f) {
    const Face face = kFaces[f];
    const double y_min = face_y_min(face);
    face_.clear();
    // Cheap frustum rejection: every vertex beyond one of the window's four sides or the near plane.
    bool any_near = false, any_left = false, any_right = false, any_below = false, any_above = false;
    for (const glm::dvec3& l : local_) {
      const glm::dvec3 q = to_face(face, l);
      face_.push_back(q);
      any_near = any_near || q.z >= near_;
      any_left = any_left || q.x >= -q.z;
      any_right = any_right || q.x <= q.z;
      any_below = any_below || q.y >= y_min * q.z;
      any_above = any_above || q.y <= q.z;
    }
    if (!(any_near && any_left && any_right && any_below && any_above)) continue;
    clip_to_near(face_, near_, clipped_);
    faces_[f].draw(clipped_, to_face(face, normal), offset, id);
  }
}

void HemicubeRenderer::render_row(int i, double* row) {
  const int n = static_cast<int>(scene_.patches.size());
  std::fill(row, row + n, 0.0);
  const PatchPolygon& self = scene_.patches[static_cast<std::size_t>(i)];
  const Frame frame = make_frame(self.centroid, self.normal);
  for (FaceBuffer& face : faces_) face.clear();

  // Patches first, occluders after, each in index order: the drawing order decides depth ties, and
  // a fixed order keeps the row independent of which thread renders it.
  for (int j = 0; j < n; ++j)
    if (j != i) draw_polygon(frame, scene_.patches[static_cast<std::size_t>(j)], j);
  for (const PatchPolygon& occluder : scene_.occluders) draw_polygon(frame, occluder, kNoPatch);

  for (std::size_t f = 0; f < faces_.size(); ++f) {
    const std::vector<double>& delta = f == 0 ? deltas_.top : deltas_.side;
    const auto items = faces_[f].items();
    for (std::size_t p = 0; p < items.size(); ++p)
      if (items[p] != kNoPatch) row[items[p]] += delta[p];
  }
}

}  // namespace radbake::formfactor::hemicube
