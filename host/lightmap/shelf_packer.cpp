#include "lightmap/shelf_packer.h"

#include <algorithm>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

namespace radbake::lightmap {

namespace {

// Tallest first, then widest, then input order: deterministic.
std::vector<std::size_t> shelf_order(const std::vector<RectSize>& rects, int width, int height) {
  for (std::size_t i = 0; i < rects.size(); ++i)
    if (rects[i].width < 1 || rects[i].height < 1 || rects[i].width > width || rects[i].height > height)
      throw std::invalid_argument("shelf packer: rectangle " + std::to_string(i) + " (" + std::to_string(rects[i].width) + " × " +
                                  std::to_string(rects[i].height) + ") does not fit a strip " + std::to_string(width) + " wide" +
                                  (height < std::numeric_limits<int>::max() ? " and " + std::to_string(height) + " high" : ""));
  std::vector<std::size_t> order(rects.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (rects[a].height != rects[b].height) return rects[a].height > rects[b].height;
    return rects[a].width > rects[b].width;
  });
  return order;
}

}  // namespace

PagedPacking pack_shelf_pages(const std::vector<RectSize>& rects, int width, int height) {
  const std::vector<std::size_t> order = shelf_order(rects, width, height);
  PagedPacking packing;
  packing.placements.resize(rects.size());
  if (rects.empty()) return packing;
  packing.pages.push_back({0, 0});
  int shelf_top = 0, shelf_height = 0, cursor = 0;
  for (std::size_t i : order) {
    if (cursor + rects[i].width > width) {  // a new shelf below the current one
      shelf_top += shelf_height;
      shelf_height = 0;
      cursor = 0;
    }
    if (shelf_top + std::max(shelf_height, rects[i].height) > height) {  // a new page
      packing.pages.push_back({0, 0});
      shelf_top = shelf_height = cursor = 0;
    }
    const int page = static_cast<int>(packing.pages.size()) - 1;
    packing.placements[i] = {page, {cursor, shelf_top}};
    cursor += rects[i].width;
    shelf_height = std::max(shelf_height, rects[i].height);
    RectSize& used = packing.pages.back();
    used.width = std::max(used.width, cursor);
    used.height = std::max(used.height, shelf_top + shelf_height);
  }
  return packing;
}

Packing pack_shelves(const std::vector<RectSize>& rects, int width) {
  const std::vector<std::size_t> order = shelf_order(rects, width, std::numeric_limits<int>::max());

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
