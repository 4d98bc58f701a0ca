#include "atlas_checks.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <glm/common.hpp>

namespace radbake::lightmap::testing {

namespace {

std::size_t texel_index(const Atlas& atlas, int x, int y) {
  return static_cast<std::size_t>(y) * static_cast<std::size_t>(atlas.width) + static_cast<std::size_t>(x);
}

// The chart a patch is drawn in on this atlas (page), -1 for none. A chart may hold several
// surfaces (lightmap/chart_grouping.h): what must not touch or leak is another chart.
int chart_of(const Atlas& atlas, const scene::PatchMesh& mesh, int patch) {
  if (patch < 0) return -1;
  const auto surface = static_cast<std::size_t>(mesh.patches[static_cast<std::size_t>(patch)].surface);
  return surface < atlas.surface_chart.size() ? atlas.surface_chart[surface] : -1;
}

}  // namespace

std::vector<glm::dvec2> texel_corners(const Atlas& atlas, const scene::PatchMesh& mesh, int patch) {
  const scene::Patch& p = mesh.patches[static_cast<std::size_t>(patch)];
  std::vector<glm::dvec2> corners;
  for (int k = 0; k < p.vertex_count; ++k)
    corners.push_back(atlas.uv[static_cast<std::size_t>(p.vertices[static_cast<std::size_t>(k)])] *
                      glm::dvec2(atlas.width, atlas.height));
  return corners;
}

bool inside_convex(const std::vector<glm::dvec2>& polygon, glm::dvec2 point, double margin) {
  double area = 0.0;
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    const glm::dvec2 a = polygon[k], b = polygon[(k + 1) % polygon.size()];
    area += a.x * b.y - a.y * b.x;
  }
  const double winding = area > 0.0 ? 1.0 : -1.0;
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    const glm::dvec2 a = polygon[k], b = polygon[(k + 1) % polygon.size()];
    const glm::dvec2 edge = b - a, to = point - a;
    const double distance = winding * (edge.x * to.y - edge.y * to.x) / std::hypot(edge.x, edge.y);
    if (distance < margin) return false;
  }
  return true;
}

std::vector<std::string> overlaps(const Atlas& atlas, const scene::PatchMesh& mesh) {
  std::vector<std::string> problems;
  std::vector<int> owner_chart(atlas.texel_patch.size(), -1);
  for (int p = 0; p < static_cast<int>(mesh.patches.size()); ++p) {
    if (chart_of(atlas, mesh, p) < 0) continue;  // on another page
    const std::vector<glm::dvec2> corners = texel_corners(atlas, mesh, p);
    glm::dvec2 lo = corners[0], hi = corners[0];
    for (const glm::dvec2& c : corners) lo = glm::min(lo, c), hi = glm::max(hi, c);
    for (int y = std::max(0, static_cast<int>(lo.y) - 1); y <= std::min(atlas.height - 1, static_cast<int>(hi.y) + 1); ++y)
      for (int x = std::max(0, static_cast<int>(lo.x) - 1); x <= std::min(atlas.width - 1, static_cast<int>(hi.x) + 1); ++x) {
        const glm::dvec2 centre(x + 0.5, y + 0.5);
        const std::size_t t = texel_index(atlas, x, y);
        if (inside_convex(corners, centre, -1e-9)) {
          const int chart = chart_of(atlas, mesh, p);
          if (owner_chart[t] >= 0 && owner_chart[t] != chart)
            problems.push_back("texel (" + std::to_string(x) + ", " + std::to_string(y) + ") inside charts " +
                               std::to_string(owner_chart[t]) + " and " + std::to_string(chart));
          owner_chart[t] = chart;
        }
        if (inside_convex(corners, centre, 1e-6) && atlas.texel_patch[t] != p)
          problems.push_back("texel (" + std::to_string(x) + ", " + std::to_string(y) + ") lies inside patch " +
                             std::to_string(p) + " but the atlas gives it to " + std::to_string(atlas.texel_patch[t]));
      }
  }
  return problems;
}

std::vector<std::string> gutter_violations(const Atlas& atlas, const scene::PatchMesh& mesh, int padding) {
  std::vector<std::string> problems;
  for (int y = 0; y < atlas.height; ++y)
    for (int x = 0; x < atlas.width; ++x) {
      const int here = chart_of(atlas, mesh, atlas.texel_patch[texel_index(atlas, x, y)]);
      if (here < 0) continue;
      for (int dy = -padding; dy <= padding; ++dy)
        for (int dx = -padding; dx <= padding; ++dx) {
          const int nx = x + dx, ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= atlas.width || ny >= atlas.height) continue;
          const int there = chart_of(atlas, mesh, atlas.texel_patch[texel_index(atlas, nx, ny)]);
          if (there >= 0 && there != here)
            problems.push_back("texels (" + std::to_string(x) + ", " + std::to_string(y) + ") of chart " + std::to_string(here) +
                               " and (" + std::to_string(nx) + ", " + std::to_string(ny) + ") of chart " + std::to_string(there) +
                               " are too close");
        }
    }
  return problems;
}

std::vector<std::string> patches_without_texel(const Atlas& atlas, const scene::PatchMesh& mesh) {
  std::vector<bool> seen(mesh.patches.size(), false);
  for (int p : atlas.texel_patch)
    if (p >= 0) seen[static_cast<std::size_t>(p)] = true;
  std::vector<std::string> problems;
  for (std::size_t p = 0; p < seen.size(); ++p)
    if (!seen[p] && chart_of(atlas, mesh, static_cast<int>(p)) >= 0)
      problems.push_back("patch " + std::to_string(p) + " holds no texel centre");
  return problems;
}

std::vector<std::string> uvs_out_of_range(const Atlas& atlas, const scene::PatchMesh& mesh) {
  std::vector<std::string> problems;
  for (const scene::Patch& patch : mesh.patches)
    for (int k = 0; k < patch.vertex_count && atlas.surface_chart[static_cast<std::size_t>(patch.surface)] >= 0; ++k) {
      const glm::dvec2 uv = atlas.uv[static_cast<std::size_t>(patch.vertices[static_cast<std::size_t>(k)])];
      if (!(uv.x >= 0.0 && uv.x <= 1.0 && uv.y >= 0.0 && uv.y <= 1.0))
        problems.push_back("vertex " + std::to_string(patch.vertices[static_cast<std::size_t>(k)]) + " has UV (" +
                           std::to_string(uv.x) + ", " + std::to_string(uv.y) + ")");
    }
  return problems;
}

std::vector<std::string> bilinear_leaks(const Atlas& atlas, const scene::PatchMesh& mesh, int per_patch) {
  std::vector<std::string> problems;
  const int steps = std::max(2, static_cast<int>(std::sqrt(per_patch)));
  for (int p = 0; p < static_cast<int>(mesh.patches.size()); ++p) {
    const int chart = chart_of(atlas, mesh, p);
    if (chart < 0) continue;  // on another page
    const std::vector<glm::dvec2> c = texel_corners(atlas, mesh, p);
    // Points of the patch on a (steps + 1)² lattice of its bilinear / barycentric parameters,
    // boundary included.
    for (int i = 0; i <= steps; ++i)
      for (int j = 0; j <= steps; ++j) {
        const double s = static_cast<double>(i) / steps, t = static_cast<double>(j) / steps;
        const glm::dvec2 point = c.size() == 4 ? (1 - s) * (1 - t) * c[0] + s * (1 - t) * c[1] + s * t * c[2] + (1 - s) * t * c[3]
                                               : (1 - s) * c[0] + s * (1 - t) * c[1] + s * t * c[2];
        const int x0 = static_cast<int>(std::floor(point.x - 0.5)), y0 = static_cast<int>(std::floor(point.y - 0.5));
        for (int y = y0; y <= y0 + 1; ++y)
          for (int x = x0; x <= x0 + 1; ++x) {
            const std::string where = "patch " + std::to_string(p) + " at (" + std::to_string(point.x) + ", " +
                                      std::to_string(point.y) + ") reads texel (" + std::to_string(x) + ", " + std::to_string(y) +
                                      ")";
            if (x < 0 || y < 0 || x >= atlas.width || y >= atlas.height) {
              problems.push_back(where + " outside the atlas");
              continue;
            }
            const int source = atlas.texel_source[texel_index(atlas, x, y)];
            if (source < 0) {
              problems.push_back(where + ", which is background");
              continue;
            }
            const int source_chart = chart_of(atlas, mesh, atlas.texel_patch[static_cast<std::size_t>(source)]);
            if (source_chart != chart) problems.push_back(where + ", which repeats chart " + std::to_string(source_chart));
          }
      }
  }
  return problems;
}

std::string first_lines(const std::vector<std::string>& problems) {
  std::ostringstream text;
  text << problems.size() << " problems";
  for (std::size_t i = 0; i < std::min<std::size_t>(problems.size(), 8); ++i) text << "\n  " << problems[i];
  return text.str();
}

}  // namespace radbake::lightmap::testing
