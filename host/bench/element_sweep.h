// `radbake bench SCENE --sweep elements`: the two-level solve's grid (issue 15's link-bytes target:
// at most 3.7 MB sent at a view error no worse than normal's on the Cornell box). Shooter patch size
// × elements per side, beside the normal preset it is measured against, on the default sweep's
// reference; the table's link bytes and view RMS are the two figures the target names.
#pragma once

#include "bench/sweep.h"

namespace radbake::bench {

// The shooter sizes (mesh scale/N) and elements per side the grid crosses.
struct ElementGrid {
  std::vector<int> per_scale{5, 6, 7, 8, 9};  // /10 sent 7.9 MB at 2 × 2 already (at the extent's size)
  std::vector<int> per_side{2, 3, 4};
};

Sweep make_element_sweep(const ElementGrid& grid = {});

}  // namespace radbake::bench
