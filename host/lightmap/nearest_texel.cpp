#include "lightmap/nearest_texel.h"

#include <limits>
#include <stdexcept>

namespace radbake::lightmap {

std::vector<int> nearest_seed(const std::vector<bool>& seed, int width, int height) {
  const std::size_t count = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  if (width < 0 || height < 0 || seed.size() != count)
    throw std::invalid_argument("nearest_seed: mask size does not match the grid");
  const auto at = [width](int x, int y) {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x);
  };
  constexpr int none = -1;

  // Pass 1, down each column: the nearest seed row in that column (two sweeps).
  std::vector<int> column_seed(count, none);
  for (int x = 0; x < width; ++x) {
    int last = none;
    for (int y = 0; y < height; ++y) {
      if (seed[at(x, y)]) last = y;
      column_seed[at(x, y)] = last;
    }
    last = none;
    for (int y = height - 1; y >= 0; --y) {
      if (seed[at(x, y)]) last = y;
      const int above = column_seed[at(x, y)];
      if (last != none && (above == none || last - y < y - above)) column_seed[at(x, y)] = last;
    }
  }

  // Pass 2, along each row: minimise (x − q)² + f(q), f(q) the squared column distance at q, by
  // the lower envelope of the parabolas rooted at the columns that have a seed.
  std::vector<int> nearest(count, none);
  std::vector<int> roots(static_cast<std::size_t>(width));
  std::vector<double> bounds(static_cast<std::size_t>(width) + 1);
  std::vector<double> f(static_cast<std::size_t>(width));
  for (int y = 0; y < height; ++y) {
    int k = -1;  // index of the envelope's last parabola
    for (int q = 0; q < width; ++q) {
      const int row = column_seed[at(q, y)];
      if (row == none) continue;
      f[static_cast<std::size_t>(q)] = static_cast<double>(row - y) * static_cast<double>(row - y);
      const auto crossing = [&](int r) {
        const double fq = f[static_cast<std::size_t>(q)] + static_cast<double>(q) * q;
        const double fr = f[static_cast<std::size_t>(r)] + static_cast<double>(r) * r;
        return (fq - fr) / (2.0 * (q - r));
      };
      double s = -std::numeric_limits<double>::infinity();
      while (k >= 0) {
        s = crossing(roots[static_cast<std::size_t>(k)]);
        if (s > bounds[static_cast<std::size_t>(k)]) break;
        --k;
      }
      ++k;
      roots[static_cast<std::size_t>(k)] = q;
      bounds[static_cast<std::size_t>(k)] = k == 0 ? -std::numeric_limits<double>::infinity() : s;
      bounds[static_cast<std::size_t>(k) + 1] = std::numeric_limits<double>::infinity();
    }
    if (k < 0) continue;  // no seed anywhere in the grid
    int j = 0;
    for (int x = 0; x < width; ++x) {
      while (bounds[static_cast<std::size_t>(j) + 1] < x) ++j;
      const int q = roots[static_cast<std::size_t>(j)];
      nearest[at(x, y)] = static_cast<int>(at(q, column_seed[at(q, y)]));
    }
  }
  return nearest;
}

}  // namespace radbake::lightmap
