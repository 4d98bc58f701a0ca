// Embree 3 holding every patch and occluder as triangles (convex polygons fanned from vertex 0, so
// quads split in two), answering "is the segment from p to q blocked?" for packets of segments.
//
// Built with RTC_SCENE_FLAG_ROBUST, so that a segment through a shared edge or the diagonal of a
// split quad is not let through a crack. The two patches of a pair never block their own
// segments: hits on their triangles are rejected by a context filter function (a non-planar
// patch's two triangles could otherwise shadow each other), and each end of the segment is lifted
// off its patch along the patch's normal by a length relative to the scene, so that a coplanar
// neighbour of an end point, which the segment leaves at a grazing angle, is not hit through float
// rounding of the end point. Lifting (rather than trimming the segment's ends) keeps a point under
// a block inside the block: a floor patch a block stands on is hidden by it to the last ray, even
// at sample points next to the block's edge.
//
// Queries may run on many threads at once; Embree calls run on the calling thread.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <embree3/rtcore.h>
#include <glm/vec3.hpp>

#include "formfactor/patch_geometry.h"

namespace radbake::formfactor::raycast {

class OcclusionScene {
 public:
  // The widest packet a query takes.
  static constexpr std::size_t kMaxPacket = 16;

  // `scale`: the scene's size, the unit of the end lift. `build_threads` > 0 limits Embree's own
  // (TBB) threads for building the BVH; 0 lets it use all.
  OcclusionScene(const FormFactorScene& scene, double scale, int build_threads);
  OcclusionScene(const OcclusionScene&) = delete;
  OcclusionScene& operator=(const OcclusionScene&) = delete;

  // For k < from.size() (≤ kMaxPacket, to.size() the same): out[k] = 1 when some triangle
  // other than those of patches `ignore_a` and `ignore_b` crosses the segment from[k] → to[k],
  // from[k] a point of patch ignore_a and to[k] one of ignore_b, each lifted off its patch (an id
  // that is no patch: not lifted), else 0. One rtcOccluded4, 8 or 16 call, the narrowest that fits.
  void blocked(std::span<const glm::dvec3> from, std::span<const glm::dvec3> to, int ignore_a, int ignore_b,
               std::span<std::uint8_t> out) const;

  std::size_t triangle_count() const { return owner_.size(); }

 private:
  struct ReleaseDevice {
    void operator()(RTCDevice d) const { rtcReleaseDevice(d); }
  };
  struct ReleaseScene {
    void operator()(RTCScene s) const { rtcReleaseScene(s); }
  };
  // Declared in this order so that the scene is released before its device, and the device
  // before the string its error callback writes to.
  std::string error_;  // the last message from Embree's error callback
  std::unique_ptr<RTCDeviceTy, ReleaseDevice> device_;
  std::unique_ptr<RTCSceneTy, ReleaseScene> scene_;
  std::vector<std::int32_t> owner_;  // triangle (primID) → patch id, or −1 for an occluder
  std::vector<glm::dvec3> normals_;  // patch id → its unit normal, the direction of the lift
  double lift_;                      // how far each end of a segment is lifted off its patch
};

}  // namespace radbake::formfactor::raycast
