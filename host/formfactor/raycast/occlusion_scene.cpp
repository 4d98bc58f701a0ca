#include "formfactor/raycast/occlusion_scene.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>

#include <glm/geometric.hpp>

namespace radbake::formfactor::raycast {
namespace {

// How far each end of a segment is lifted off its patch along the patch's normal, relative to the
// scene's size. Float end points are off their planes by about 6e-8 of the scene; lifted by 170
// times that, a segment cannot cross a coplanar neighbour of an end through that rounding, however
// grazing its angle. A lifted end stays on the same side of every surface that meets the patch at
// an angle (a block standing on a floor patch still hides it: the lifted point is inside the
// block). What is lost is an occluder lying within 1e-5 of the scene in front of a patch.
constexpr double kRelativeLift = 1e-5;

// The pair whose segments a query traces: Embree hands the context back to the filter function,
// which reads the pair from the struct the context begins.
struct PairContext {
  RTCIntersectContext context;  // first member, so the pointer Embree passes back is this struct's
  const std::int32_t* owner;
  std::int32_t ignore_a, ignore_b;
};

// Rejects candidate hits on the pair's own triangles; every other hit ends the occlusion query.
void ignore_own_triangles(const RTCFilterFunctionNArguments* args) {
  const auto* pair = reinterpret_cast<const PairContext*>(args->context);
  for (unsigned k = 0; k < args->N; ++k) {
    if (args->valid[k] != -1) continue;
    const std::int32_t owner = pair->owner[RTCHitN_primID(args->hit, args->N, k)];
    if (owner >= 0 && (owner == pair->ignore_a || owner == pair->ignore_b)) args->valid[k] = 0;
  }
}

void record_error(void* user, RTCError, const char* message) {
  *static_cast<std::string*>(user) = message ? message : "unknown Embree error";
}

// Fills a W-wide packet and runs the matching rtcOccluded.
template <typename Packet, std::size_t W>
void trace(RTCScene scene, PairContext& pair, std::span<const glm::dvec3> from, std::span<const glm::dvec3> to,
           const glm::dvec3& lift_from, const glm::dvec3& lift_to, std::span<std::uint8_t> blocked,
           void (*occluded)(const int*, RTCScene, RTCIntersectContext*, Packet*)) {
  alignas(64) Packet packet;
  alignas(64) int valid[W];
  for (std::size_t k = 0; k < W; ++k) {
    valid[k] = 0;
    packet.mask[k] = 0xFFFFFFFFu;
    packet.id[k] = static_cast<unsigned>(k);
    packet.flags[k] = 0;
    packet.time[k] = 0.0f;
    packet.org_x[k] = packet.org_y[k] = packet.org_z[k] = 0.0f;
    packet.dir_x[k] = packet.dir_y[k] = 0.0f;
    packet.dir_z[k] = 1.0f;
    packet.tnear[k] = 0.0f;
    packet.tfar[k] = 0.0f;
    if (k >= from.size()) continue;
    blocked[k] = 0;
    const glm::dvec3 start = from[k] + lift_from;
    const glm::dvec3 d = to[k] + lift_to - start;
    if (!(glm::dot(d, d) > 0.0)) continue;  // the lifted ends meet: nothing lies between them
    valid[k] = -1;
    packet.org_x[k] = static_cast<float>(start.x);
    packet.org_y[k] = static_cast<float>(start.y);
    packet.org_z[k] = static_cast<float>(start.z);
    packet.dir_x[k] = static_cast<float>(d.x);
    packet.dir_y[k] = static_cast<float>(d.y);
    packet.dir_z[k] = static_cast<float>(d.z);
    packet.tnear[k] = 0.0f;
    packet.tfar[k] = 1.0f;
  }
  occluded(valid, scene, &pair.context, &packet);
  // Embree marks an occluded ray by setting its tfar to −∞.
  for (std::size_t k = 0; k < from.size(); ++k)
    if (valid[k] == -1 && packet.tfar[k] == -std::numeric_limits<float>::infinity()) blocked[k] = 1;
}

}  // namespace

OcclusionScene::OcclusionScene(const FormFactorScene& scene, double scale, int build_threads) : lift_(kRelativeLift * scale) {
  const std::string config = build_threads > 0 ? "threads=" + std::to_string(build_threads) : "";
  device_.reset(rtcNewDevice(config.c_str()));
  if (!device_)
    throw std::runtime_error("Embree: cannot create a device (error " +
                             std::to_string(static_cast<int>(rtcGetDeviceError(nullptr))) + ")");
  rtcSetDeviceErrorFunction(device_.get(), record_error, &error_);

  std::vector<float> vertices;
  std::vector<unsigned> indices;
  auto add = [&](const PatchPolygon& p, std::int32_t owner) {
    if (p.vertices.size() < 3) return;
    const unsigned base = static_cast<unsigned>(vertices.size() / 3);
    for (const glm::dvec3& v : p.vertices)
      for (int c = 0; c < 3; ++c) vertices.push_back(static_cast<float>(v[c]));
    for (unsigned k = 1; k + 1 < p.vertices.size(); ++k) {
      indices.insert(indices.end(), {base, base + k, base + k + 1});
      owner_.push_back(owner);
    }
  };
  for (std::size_t i = 0; i < scene.patches.size(); ++i) add(scene.patches[i], static_cast<std::int32_t>(i));
  normals_.reserve(scene.patches.size());
  for (const PatchPolygon& p : scene.patches) normals_.push_back(p.normal);
  for (const PatchPolygon& o : scene.occluders) add(o, -1);

  scene_.reset(rtcNewScene(device_.get()));
  if (!scene_) throw std::runtime_error("Embree: cannot create a scene: " + error_);
  rtcSetSceneFlags(scene_.get(), static_cast<RTCSceneFlags>(RTC_SCENE_FLAG_ROBUST | RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION));
  // Built once and traced n²/2 × N times: the slower, better (SAH) build pays for itself.
  rtcSetSceneBuildQuality(scene_.get(), RTC_BUILD_QUALITY_HIGH);
  if (!owner_.empty()) {
    RTCGeometry geometry = rtcNewGeometry(device_.get(), RTC_GEOMETRY_TYPE_TRIANGLE);
    // Embree's own buffers, which it pads as its SIMD loads require.
    auto* v = static_cast<float*>(
        rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), vertices.size() / 3));
    auto* t = static_cast<unsigned*>(
        rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), indices.size() / 3));
    if (v && t) {
      std::copy(vertices.begin(), vertices.end(), v);
      std::copy(indices.begin(), indices.end(), t);
      rtcCommitGeometry(geometry);
      rtcAttachGeometry(scene_.get(), geometry);
    }
    rtcReleaseGeometry(geometry);  // the scene holds its own reference
  }
  rtcCommitScene(scene_.get());
  if (rtcGetDeviceError(device_.get()) != RTC_ERROR_NONE || !error_.empty())
    throw std::runtime_error("Embree: " + (error_.empty() ? std::string("scene build failed") : error_));
}

void OcclusionScene::blocked(std::span<const glm::dvec3> from, std::span<const glm::dvec3> to, int ignore_a, int ignore_b,
                             std::span<std::uint8_t> out) const {
  if (from.empty()) return;
  PairContext pair;
  rtcInitIntersectContext(&pair.context);
  // A pair's segments run between the same two patches: coherent packets.
  pair.context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  pair.context.filter = ignore_own_triangles;
  pair.owner = owner_.data();
  pair.ignore_a = ignore_a;
  pair.ignore_b = ignore_b;
  auto lift = [&](int patch) {
    return patch >= 0 && static_cast<std::size_t>(patch) < normals_.size() ? lift_ * normals_[static_cast<std::size_t>(patch)]
                                                                           : glm::dvec3(0.0);
  };
  const glm::dvec3 lift_from = lift(ignore_a), lift_to = lift(ignore_b);
  if (from.size() <= 4) trace<RTCRay4, 4>(scene_.get(), pair, from, to, lift_from, lift_to, out, rtcOccluded4);
  else if (from.size() <= 8) trace<RTCRay8, 8>(scene_.get(), pair, from, to, lift_from, lift_to, out, rtcOccluded8);
  else trace<RTCRay16, 16>(scene_.get(), pair, from, to, lift_from, lift_to, out, rtcOccluded16);
}

}  // namespace radbake::formfactor::raycast
