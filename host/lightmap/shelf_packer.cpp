#include "lightmap/shelf_packer.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>

namespace radbake::lightmap {

Packing pack_shelves(const std::vector<RectSize>& rects, int width) {
  for (std::size_t i = 0; i < rects.size(); ++i)
    if (rects[i].width < 1 || rects[i].height < 1 || rects[i].width > width)
      throw std::invalid_argument("shelf packer: rectangle " + std::to_string(i) + " (" + std::to_string(rects[i].width) + " × " +
                                  std::to_string(rects[i].height) + ") does not fit a strip " + std::to_string(width) + " wide");
  // Tallest first, then widest, then input order: deterministic.
  std::vector<std::size_t> order(rects.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (rects[a].height != rects[b].height) return rects[a].height > rects[b].height;
    return rects[a].width > rects[b].width;
  });

  Packing packing;
  packing.placements.resize(rects.size());
  int shelf_top = 0, shelf_height = 0, cursor = 0;
  for (std::size_t i : order) {
    if (cursor + rects[i].width > width) {  // a new shelf below the current one
      shelf_top += shelf_height;
      shelf_height = 0;
      cursor = 0;
    }
    packing.placements[i] = {cursor, shelf_top};
    cursor += rects[i].width;
    shelf_height = std::max(shelf_height, rects[i].height);
  }
  packing.height = shelf_top + shelf_height;
  return packing;
}

}  // namespace radbake::lightmap
