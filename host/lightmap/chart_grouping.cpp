#include "lightmap/chart_grouping.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <map>
#include <numbers>
#include <set>

#include <glm/geometric.hpp>

namespace radbake::lightmap {

namespace {

struct SurfaceInfo {
  bool solved = false;
  int material = 0;
  double area = 0.0;
  glm::dvec3 weighted{0.0};  // area × normal, summed over its patches
  glm::dvec3 normal{0.0};
  std::set<int> neighbours;  // surfaces with a vertex at one of its vertices' positions
};

std::vector<SurfaceInfo> surface_info(const scene::PatchMesh& mesh) {
  int count = 0;
  for (const scene::Patch& p : mesh.patches) count = std::max(count, p.surface + 1);
  std::vector<SurfaceInfo> info(static_cast<std::size_t>(count));
  // Vertices are not shared between surfaces, but a scene vertex two surfaces share is copied to
  // each at the same exact position.
  std::map<std::array<double, 3>, std::set<int>> at;
  for (const scene::Patch& p : mesh.patches) {
    SurfaceInfo& s = info[static_cast<std::size_t>(p.surface)];
    s.solved = true;
    s.material = p.material;
    s.area += p.area;
    s.weighted += p.area * p.normal;
    for (int k = 0; k < p.vertex_count; ++k) {
      const glm::dvec3& q = mesh.positions[static_cast<std::size_t>(p.vertices[static_cast<std::size_t>(k)])];
      at[{q.x, q.y, q.z}].insert(p.surface);
    }
  }
  for (SurfaceInfo& s : info) {
    const double length = glm::length(s.weighted);
    if (length > 0.0) s.normal = s.weighted / length;
  }
  for (const auto& [position, surfaces] : at)
    for (int a : surfaces)
      for (int b : surfaces)
        if (a != b) info[static_cast<std::size_t>(a)].neighbours.insert(b);
  return info;
}

}  // namespace

std::vector<std::vector<int>> group_chart_surfaces(const scene::PatchMesh& mesh, double cone_degrees) {
  std::vector<SurfaceInfo> info = surface_info(mesh);
  const double cos_cone = std::cos(cone_degrees * std::numbers::pi / 180.0);
  std::vector<bool> charted(info.size(), false);
  std::vector<std::vector<int>> charts;
  for (std::size_t seed = 0; seed < info.size(); ++seed) {
    if (!info[seed].solved || charted[seed]) continue;
    std::vector<int> members{static_cast<int>(seed)};
    charted[seed] = true;
    glm::dvec3 sum = info[seed].weighted;
    std::set<int> tried{static_cast<int>(seed)};
    std::deque<int> queue(info[seed].neighbours.begin(), info[seed].neighbours.end());
    if (cone_degrees > 0.0)
      while (!queue.empty()) {
        const int c = queue.front();
        queue.pop_front();
        const SurfaceInfo& candidate = info[static_cast<std::size_t>(c)];
        if (!tried.insert(c).second || charted[static_cast<std::size_t>(c)] || !candidate.solved ||
            candidate.material != info[seed].material)
          continue;
        const glm::dvec3 summed = sum + candidate.weighted;
        if (!(glm::length(summed) > 0.0)) continue;  // facing opposite ways: no mean to be near
        const glm::dvec3 mean = glm::normalize(summed);
        const auto within = [&](int s) { return glm::dot(info[static_cast<std::size_t>(s)].normal, mean) >= cos_cone; };
        if (!within(c) || !std::all_of(members.begin(), members.end(), within)) continue;
        members.push_back(c);
        charted[static_cast<std::size_t>(c)] = true;
        sum += candidate.weighted;
        for (int n : candidate.neighbours)
          if (!tried.count(n)) queue.push_back(n);
      }
    std::sort(members.begin(), members.end());
    charts.push_back(std::move(members));
  }
  return charts;
}

}  // namespace radbake::lightmap
