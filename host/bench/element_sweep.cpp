#include "bench/element_sweep.h"

#include <string>

namespace radbake::bench {

Sweep make_element_sweep(const ElementGrid& grid) {
  Sweep s = make_sweep(false);  // its reference (extent/24, the accurate kernel)
  std::vector<SweepPoint> points;
  for (const SweepPoint& p : s.points)
    if (p.preset == "normal") points.push_back(p);  // what the target is measured against
  for (const int per_scale : grid.per_scale)
    for (const int k : grid.per_side) {
      const std::string n = std::to_string(per_scale), kk = std::to_string(k);
      SweepPoint p;
      p.name = "elements-" + kk + "-extent-" + n;
      p.knob = "elements";
      p.value = kk + " x " + kk + ", scale/" + n;
      p.bake_args = {"--quality", "normal", "--elements", kk};
      p.patches_per_scale = per_scale;
      points.push_back(p);
    }
  s.points = std::move(points);
  return s;
}

}  // namespace radbake::bench
