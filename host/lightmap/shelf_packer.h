// Packing rectangles into a strip of fixed width, shelf by shelf: tallest first, each shelf as
// tall as its first rectangle, filled left to right. Simple and within a small factor of optimal
// for charts of similar heights, which a patch grid gives.
#pragma once

#include <vector>

namespace radbake::lightmap {

struct RectSize {
  int width = 0;
  int height = 0;
};

struct Placement {
  int x = 0;  // left column
  int y = 0;  // top row
};

struct Packing {
  std::vector<Placement> placements;  // [rect], in input order
  int height = 0;                     // rows used
};

// Every rectangle must be at most `width` wide and at least 1 × 1 (std::invalid_argument).
// Rectangles touch each other: callers add their own gaps to the sizes.
Packing pack_shelves(const std::vector<RectSize>& rects, int width);

struct PagedPlacement {
  int page = 0;
  Placement at;  // within the page
};

struct PagedPacking {
  std::vector<PagedPlacement> placements;  // [rect], in input order
  std::vector<RectSize> pages;             // [page] → the columns and rows it uses
};

// The same shelves, cut into pages at most `width` × `height`: a shelf that would reach past
// `height` starts the next page. Every rectangle must fit one page (std::invalid_argument).
PagedPacking pack_shelf_pages(const std::vector<RectSize>& rects, int width, int height);

}  // namespace radbake::lightmap
