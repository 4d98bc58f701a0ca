// The key of an undirected edge between two vertex indices: the same for (a, b) and (b, a), so a
// map from keys finds the triangles on either side of an edge.
#pragma once

#include <algorithm>
#include <cstdint>

namespace radbake::scene {

inline std::uint64_t edge_key(int a, int b) {
  return static_cast<std::uint64_t>(std::min(a, b)) << 32 | static_cast<std::uint32_t>(std::max(a, b));
}

}  // namespace radbake::scene
