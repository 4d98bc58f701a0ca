#include "lightmap/scene_uv_layout.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "lightmap/nearest_texel.h"
#include "lightmap/patch_interpolation.h"
#include "scene/number_text.h"

namespace radbake::lightmap {

namespace {

// Items (patches, UV triangles) by the cells of a uniform grid their bounding boxes touch.
class SpatialGrid {
 public:
  SpatialGrid(glm::dvec3 origin, double cell) : origin_(origin), cell_(cell) {}
  void insert(int item, glm::dvec3 lo, glm::dvec3 hi) {
    const glm::ivec3 a = cell_of(lo), b = cell_of(hi);
    for (int z = a.z; z <= b.z; ++z)
      for (int y = a.y; y <= b.y; ++y)
        for (int x = a.x; x <= b.x; ++x) cells_[key({x, y, z})].push_back(item);
  }
  const std::vector<int>& at(glm::dvec3 point) const {
    const auto found = cells_.find(key(cell_of(point)));
    return found == cells_.end() ? empty_ : found->second;
  }

 private:
  glm::ivec3 cell_of(glm::dvec3 p) const {
    const glm::dvec3 c = glm::floor((p - origin_) / cell_);
    return glm::ivec3(glm::clamp(c, glm::dvec3(0.0), glm::dvec3(kSide - 1)));
  }
  static std::uint64_t key(glm::ivec3 c) {
    return (static_cast<std::uint64_t>(c.x) << 42) | (static_cast<std::uint64_t>(c.y) << 21) | static_cast<std::uint64_t>(c.z);
  }
  static constexpr int kSide = 1 << 20;
  glm::dvec3 origin_;
  double cell_;
  std::unordered_map<std::uint64_t, std::vector<int>> cells_;
  std::vector<int> empty_;
};

// A patch in its own plane: an orthonormal basis and the corners in it.
struct PlanarPatch {
  glm::dvec3 u{0.0}, v{0.0};
  PatchPolygon polygon;
  glm::dvec2 project(glm::dvec3 p) const { return {glm::dot(p, u), glm::dot(p, v)}; }
};

PlanarPatch planar_patch(const scene::PatchMesh& mesh, const scene::Patch& patch) {
  PlanarPatch out;
  const glm::dvec3 n = patch.normal;
  const glm::dvec3 a = std::abs(n.x) < 0.9 ? glm::dvec3(1.0, 0.0, 0.0) : glm::dvec3(0.0, 1.0, 0.0);
  out.u = glm::normalize(glm::cross(n, a));
  out.v = glm::cross(n, out.u);
  out.polygon.count = patch.vertex_count;
  for (int k = 0; k < patch.vertex_count; ++k)
    out.polygon.corners[static_cast<std::size_t>(k)] = out.project(
        mesh.positions[static_cast<std::size_t>(patch.vertices[static_cast<std::size_t>(k)])]);
  return out;
}

double cross2(glm::dvec2 a, glm::dvec2 b) { return a.x * b.y - a.y * b.x; }

// The point of triangle abc nearest p (Ericson, Real-Time Collision Detection, 5.1.5) and its
// barycentric weights.
glm::dvec3 closest_weights(glm::dvec3 p, glm::dvec3 a, glm::dvec3 b, glm::dvec3 c) {
  const glm::dvec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return {1, 0, 0};
  const glm::dvec3 bp = p - b;
  const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return {0, 1, 0};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double t = d1 / (d1 - d3);
    return {1 - t, t, 0};
  }
  const glm::dvec3 cp = p - c;
  const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return {0, 0, 1};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double t = d2 / (d2 - d6);
    return {1 - t, 0, t};
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double t = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {0, 1 - t, t};
  }
  const double denominator = va + vb + vc;
  if (!(std::abs(denominator) > 0)) return {1, 0, 0};  // a degenerate triangle: its first corner
  return {va / denominator, vb / denominator, vc / denominator};
}

class Locator {
 public:
  Locator(const scene::Scene& scene, const scene::PatchMesh& mesh)
      : scene_(scene), mesh_(mesh), patches_(grid()), triangles_(grid()) {
    for (std::size_t p = 0; p < mesh.patches.size(); ++p) {
      const scene::Patch& patch = mesh.patches[p];
      planar_.push_back(planar_patch(mesh, patch));
      glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-lo);
      for (int k = 0; k < patch.vertex_count; ++k) {
        lo = glm::min(lo, mesh.positions[static_cast<std::size_t>(patch.vertices[static_cast<std::size_t>(k)])]);
        hi = glm::max(hi, mesh.positions[static_cast<std::size_t>(patch.vertices[static_cast<std::size_t>(k)])]);
      }
      patches_.insert(static_cast<int>(p), lo - tolerance_, hi + tolerance_);
    }
    for (std::size_t t = 0; t < scene.lightmap_uvs.size(); ++t) {
      const auto& q = scene.lightmap_uvs[t].positions;
      const glm::dvec3 n = glm::cross(q[1] - q[0], q[2] - q[0]);
      normals_.push_back(glm::length(n) > 0 ? glm::normalize(n) : glm::dvec3(0.0));
      triangles_.insert(static_cast<int>(t), glm::min(glm::min(q[0], q[1]), q[2]) - tolerance_,
                        glm::max(glm::max(q[0], q[1]), q[2]) + tolerance_);
    }
  }

  // The patch holding `point` (within the tolerance), facing the way `facing` does if one does; -1.
  int patch_at(glm::dvec3 point, glm::dvec3 facing) const {
    int best = -1;
    double best_score = std::numeric_limits<double>::infinity();
    for (int p : patches_.at(point)) {
      const scene::Patch& patch = mesh_.patches[static_cast<std::size_t>(p)];
      const double distance = std::abs(glm::dot(point - patch.centroid, patch.normal));
      if (distance > tolerance_ || !contains(planar_[static_cast<std::size_t>(p)].polygon,
                                             planar_[static_cast<std::size_t>(p)].project(point), tolerance_))
        continue;
      const double score = distance + (glm::dot(patch.normal, facing) > 0 ? 0.0 : 1e300);
      if (score < best_score) best = p, best_score = score;
    }
    return best;
  }

  // The UV of the file's triangle nearest `point` (within the tolerance), preferring one that
  // faces the way `facing` does; nullopt if none is that near.
  std::optional<glm::dvec2> uv_at(glm::dvec3 point, glm::dvec3 facing) const {
    std::optional<glm::dvec2> best;
    double best_score = std::numeric_limits<double>::infinity();
    for (int t : triangles_.at(point)) {
      const scene::LightmapUvTriangle& tri = scene_.lightmap_uvs[static_cast<std::size_t>(t)];
      const glm::dvec3 w = closest_weights(point, tri.positions[0], tri.positions[1], tri.positions[2]);
      const glm::dvec3 nearest = w.x * tri.positions[0] + w.y * tri.positions[1] + w.z * tri.positions[2];
      const double distance = glm::length(point - nearest);
      if (distance > tolerance_) continue;
      const double score = distance + (glm::dot(normals_[static_cast<std::size_t>(t)], facing) > 0 ? 0.0 : 1e300);
      if (score < best_score) best = w.x * tri.uv[0] + w.y * tri.uv[1] + w.z * tri.uv[2], best_score = score;
    }
    return best;
  }

  const PlanarPatch& planar(int patch) const { return planar_[static_cast<std::size_t>(patch)]; }

 private:
  SpatialGrid grid() {
    glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-lo);
    for (const glm::dvec3& p : mesh_.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
    for (const scene::LightmapUvTriangle& t : scene_.lightmap_uvs)
      for (const glm::dvec3& p : t.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
    const glm::dvec3 size = hi - lo;
    const double extent = std::max({size.x, size.y, size.z, 1e-300});
    // Welding moves points by up to 1e-6 of the extent (scene/load_scene.h): ten times that.
    tolerance_ = 1e-5 * extent;
    // Cells about a patch across, but no finer than 1/128 of the extent: a large UV triangle
    // then touches at most 128² cells.
    const double cell = std::max(mesh_.patch_size, extent / 128.0);
    return SpatialGrid(lo - glm::dvec3(2 * tolerance_), cell);
  }

  const scene::Scene& scene_;
  const scene::PatchMesh& mesh_;
  double tolerance_ = 0.0;
  std::vector<PlanarPatch> planar_;
  std::vector<glm::dvec3> normals_;
  SpatialGrid patches_, triangles_;
};

void check_uvs(const scene::Scene& scene) {
  const std::string attribute = scene.lightmap_uv_attribute.empty() ? "lightmap UVs" : scene.lightmap_uv_attribute;
  if (scene.lightmap_uvs.empty())
    throw std::invalid_argument("--uv scene: " + scene.source +
                                " has no lightmap UVs (a glTF's TEXCOORD_1, an OBJ's vt); --uv atlas makes a layout");
  for (const scene::LightmapUvTriangle& t : scene.lightmap_uvs)
    for (const glm::dvec2& uv : t.uv)
      if (!(uv.x >= -1e-6 && uv.x <= 1 + 1e-6 && uv.y >= -1e-6 && uv.y <= 1 + 1e-6))
        throw std::invalid_argument("--uv scene: " + attribute + " of " + t.where + " is (" + scene::number_text(uv.x) + ", " +
                                    scene::number_text(uv.y) + "), outside [0, 1]: a lightmap layout must lie on its image");
}

int page_side(const scene::Scene& scene, double texels_per_unit, int max_size, double& used) {
  double area = 0, uv_area = 0;
  for (const scene::LightmapUvTriangle& t : scene.lightmap_uvs) {
    area += 0.5 * glm::length(glm::cross(t.positions[1] - t.positions[0], t.positions[2] - t.positions[0]));
    uv_area += 0.5 * std::abs(cross2(t.uv[1] - t.uv[0], t.uv[2] - t.uv[0]));
  }
  if (!(area > 0) || !(uv_area > 0))
    throw std::invalid_argument("--uv scene: the " + scene.lightmap_uv_attribute + " triangles have no area in " +
                                (area > 0 ? "UV" : "the scene"));
  const double scale = std::sqrt(area / uv_area);  // scene units across the whole UV square
  const double wanted = std::ceil(texels_per_unit * scale);
  const int side = static_cast<int>(std::clamp(wanted, 16.0, static_cast<double>(max_size)));
  used = side / scale;
  return side;
}

void rasterise(const scene::Scene& scene, const Locator& locator, SceneUvLayout& layout) {
  const int n = layout.size;
  const std::size_t texels = static_cast<std::size_t>(n) * static_cast<std::size_t>(n);
  layout.texel_patch.assign(texels, -1);
  layout.texel_point.assign(texels, glm::dvec3(0.0));
  std::vector<std::uint8_t> strict(texels, 0), claimed(texels, 0);
  for (const scene::LightmapUvTriangle& t : scene.lightmap_uvs) {
    const glm::dvec2 a = t.uv[0] * double(n), b = t.uv[1] * double(n), c = t.uv[2] * double(n);
    const double area = cross2(b - a, c - a);
    if (!(std::abs(area) > 1e-12)) continue;
    const glm::dvec3 facing = glm::cross(t.positions[1] - t.positions[0], t.positions[2] - t.positions[0]);
    const glm::dvec2 lo = glm::min(glm::min(a, b), c), hi = glm::max(glm::max(a, b), c);
    const int x0 = std::max(0, static_cast<int>(std::floor(lo.x - 0.5))), x1 = std::min(n - 1, static_cast<int>(std::ceil(hi.x)));
    const int y0 = std::max(0, static_cast<int>(std::floor(lo.y - 0.5))), y1 = std::min(n - 1, static_cast<int>(std::ceil(hi.y)));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const glm::dvec2 q(x + 0.5, y + 0.5);
        const double wb = cross2(q - a, c - a) / area, wc = cross2(b - a, q - a) / area, wa = 1.0 - wb - wc;
        if (std::min({wa, wb, wc}) < -1e-9) continue;
        const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(n) + static_cast<std::size_t>(x);
        claimed[i] = 1;
        if (std::min({wa, wb, wc}) > 1e-6 && strict[i] < 2) ++strict[i];
        if (layout.texel_patch[i] >= 0) continue;
        const glm::dvec3 point = wa * t.positions[0] + wb * t.positions[1] + wc * t.positions[2];
        const int patch = locator.patch_at(point, facing);
        if (patch < 0) continue;
        layout.texel_patch[i] = patch;
        layout.texel_point[i] = point;
      }
  }
  layout.claimed_texels = static_cast<std::size_t>(std::count(claimed.begin(), claimed.end(), 1));
  layout.overlapped_texels = static_cast<std::size_t>(std::count(strict.begin(), strict.end(), 2));
  layout.overlap_fraction = layout.claimed_texels
                                ? static_cast<double>(layout.overlapped_texels) / static_cast<double>(layout.claimed_texels)
                                : 0.0;
  std::vector<bool> seed(texels);
  for (std::size_t i = 0; i < texels; ++i) seed[i] = layout.texel_patch[i] >= 0;
  layout.texel_source = nearest_seed(seed, n, n);
}

}  // namespace

SceneUvLayout build_scene_uv_layout(const scene::Scene& scene, const scene::PatchMesh& mesh, double texels_per_unit,
                                    int max_size) {
  if (!std::isfinite(texels_per_unit) || !(texels_per_unit > 0))
    throw std::invalid_argument("--uv scene: texels per unit must be finite and positive, not " +
                                scene::number_text(texels_per_unit));
  if (max_size < 16)
    throw std::invalid_argument("--uv scene: the page size limit must be at least 16, not " + std::to_string(max_size));
  check_uvs(scene);
  SceneUvLayout layout;
  layout.size = page_side(scene, texels_per_unit, max_size, layout.texels_per_unit);
  const Locator locator(scene, mesh);

  // Every patch on some UV triangle, or the surface is named.
  std::map<int, std::pair<int, int>> uncovered;  // surface → (patches without UVs, patches)
  std::vector<std::optional<glm::dvec2>> centroid_uv;
  for (const scene::Patch& p : mesh.patches) {
    centroid_uv.push_back(locator.uv_at(p.centroid, p.normal));
    auto& [missing, all] = uncovered[p.surface];
    ++all;
    if (!centroid_uv.back()) ++missing;
  }
  for (const auto& [surface, counts] : uncovered)
    if (counts.first > 0) {
      const std::string& name = scene.surfaces.at(static_cast<std::size_t>(surface)).name;
      throw std::invalid_argument(
          "--uv scene: surface " + (name.empty() ? std::string() : "'" + name + "' ") + "(surface " + std::to_string(surface) +
          ") has no " + (scene.lightmap_uv_attribute.empty() ? "lightmap UVs" : scene.lightmap_uv_attribute) + " under " +
          std::to_string(counts.first) + " of its " + std::to_string(counts.second) + " patches; --uv atlas makes a layout");
    }

  rasterise(scene, locator, layout);
  if (layout.overlap_fraction > kMaxUvOverlap)
    throw std::invalid_argument("--uv scene: the " + scene.lightmap_uv_attribute + " triangles overlap on " +
                                scene::number_text(100.0 * layout.overlap_fraction) + " % of the texels they cover (" +
                                std::to_string(layout.overlapped_texels) + " of " + std::to_string(layout.claimed_texels) +
                                " at " + std::to_string(layout.size) + " × " + std::to_string(layout.size) + "), more than " +
                                scene::number_text(100.0 * kMaxUvOverlap) + " %: a texel can hold the light of one place only");

  layout.vertex_uv.assign(mesh.positions.size(), glm::dvec2(0.0));
  std::vector<bool> done(mesh.positions.size(), false);
  for (const scene::Patch& p : mesh.patches)
    for (int k = 0; k < p.vertex_count; ++k) {
      const auto v = static_cast<std::size_t>(p.vertices[static_cast<std::size_t>(k)]);
      if (done[v]) continue;
      done[v] = true;
      layout.vertex_uv[v] = locator.uv_at(mesh.positions[v], p.normal).value_or(glm::dvec2(0.0));
    }
  std::vector<bool> has_texel(mesh.patches.size(), false);
  for (int p : layout.texel_patch)
    if (p >= 0) has_texel[static_cast<std::size_t>(p)] = true;
  layout.patches_without_texel = static_cast<int>(std::count(has_texel.begin(), has_texel.end(), false));
  for (std::size_t i = 0; i < mesh.patches.size(); ++i) {
    const scene::Patch& p = mesh.patches[i];
    const PlanarPatch& planar = locator.planar(static_cast<int>(i));
    const std::array<double, 4> w = interpolation_weights(planar.polygon, planar.project(p.centroid));
    glm::dvec2 uv(0.0);
    for (int k = 0; k < p.vertex_count; ++k)
      uv += w[static_cast<std::size_t>(k)] * layout.vertex_uv[static_cast<std::size_t>(p.vertices[static_cast<std::size_t>(k)])];
    if (glm::length(uv - *centroid_uv[i]) * layout.size > 1.0) ++layout.patches_across_seam;
  }
  return layout;
}

image::LinearImage bake_scene_uv_lightmap(const SceneUvLayout& layout, const scene::PatchMesh& mesh, const LightmapValues& values,
                                          Shading shading) {
  check_values(mesh, values, shading);
  const int n = layout.size;
  image::LinearImage image(n, n);
  const std::size_t texels = layout.texel_patch.size();
  for (std::size_t t = 0; t < texels; ++t) {
    const int patch = layout.texel_patch[t];
    if (patch < 0) continue;
    glm::dvec3 value = values.per_patch.empty() ? glm::dvec3(0.0) : values.per_patch[static_cast<std::size_t>(patch)];
    if (shading == Shading::smooth) {
      const scene::Patch& p = mesh.patches[static_cast<std::size_t>(patch)];
      const PlanarPatch planar = planar_patch(mesh, p);
      const std::array<double, 4> w = interpolation_weights(planar.polygon, planar.project(layout.texel_point[t]));
      value = glm::dvec3(0.0);
      for (int k = 0; k < p.vertex_count; ++k)
        value += w[static_cast<std::size_t>(k)] *
                 values.per_vertex[static_cast<std::size_t>(p.vertices[static_cast<std::size_t>(k)])];
    }
    image.set(static_cast<int>(t % static_cast<std::size_t>(n)), static_cast<int>(t / static_cast<std::size_t>(n)),
              glm::vec3(value));
  }
  copy_texel_sources(image, layout.texel_source);
  return image;
}

}  // namespace radbake::lightmap
