#include "scene/weld.h"

#include <cmath>
#include <cstdint>
#include <unordered_map>

#include <glm/glm.hpp>

namespace radbake::scene {

namespace {

struct CellHash {
  std::size_t operator()(const glm::i64vec3& c) const {
    const auto h = static_cast<std::uint64_t>(c.x) * 0x9E3779B97F4A7C15ull ^
                   static_cast<std::uint64_t>(c.y) * 0xC2B2AE3D27D4EB4Full ^
                   static_cast<std::uint64_t>(c.z) * 0x165667B19E3779F9ull;
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};

// floor(v / cell) as a cell index, clamped to ±2^62: a point far from the origin against a small
// tolerance (or a stray vertex no face uses) would overflow the integer, which is undefined. The
// clamped cells only gather far points together; the distance test below still decides.
std::int64_t cell_index(double v, double cell) {
  constexpr double kLimit = 4611686018427387904.0;  // 2^62: its neighbours ±1 stay representable
  const double c = std::floor(v / cell);
  if (!(c > -kLimit)) return static_cast<std::int64_t>(-kLimit);
  if (c >= kLimit) return static_cast<std::int64_t>(kLimit);
  return static_cast<std::int64_t>(c);
}

}  // namespace

Weld weld_positions(const std::vector<glm::dvec3>& positions, double tolerance) {
  Weld weld;
  weld.index.resize(positions.size());
  // Cells of twice the tolerance: a match lies in the point's cell or one of its 26 neighbours.
  const double cell = tolerance > 0.0 ? 2.0 * tolerance : 1.0;
  std::unordered_map<glm::i64vec3, std::vector<int>, CellHash> grid;
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const glm::dvec3 p = positions[i];
    const glm::i64vec3 c(cell_index(p.x, cell), cell_index(p.y, cell), cell_index(p.z, cell));
    int found = -1;
    for (int dx = -1; dx <= 1 && found < 0; ++dx) {
      for (int dy = -1; dy <= 1 && found < 0; ++dy) {
        for (int dz = -1; dz <= 1 && found < 0; ++dz) {
          const auto it = grid.find(c + glm::i64vec3(dx, dy, dz));
          if (it == grid.end()) continue;
          for (int k : it->second) {
            const glm::dvec3 d = glm::abs(weld.positions[static_cast<std::size_t>(k)] - p);
            if (d.x <= tolerance && d.y <= tolerance && d.z <= tolerance) {
              found = k;
              break;
            }
          }
        }
      }
    }
    if (found < 0) {
      found = static_cast<int>(weld.positions.size());
      weld.positions.push_back(p);
      grid[c].push_back(found);
    }
    weld.index[i] = found;
  }
  return weld;
}

}  // namespace radbake::scene
