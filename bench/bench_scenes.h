// The scenes every benchmark measures on, so figures from different targets compare.
#pragma once

#include "fixed/quantise.h"
#include "analytic/analytic_scenes.h"

namespace radbake::bench {

// The closed structured scene at the given size and reflectance, its reflectance and emission
// repeated over `channels` channels (the form factors are shared, as in a real scene).
inline RadiosityProblem closed_scene(int patches, double rho, int channels) {
  RadiosityProblem p = closed_reciprocal_scene(patches, rho, 2024);
  if (channels == 1) return p;
  std::vector<double> r, e;
  for (int i = 0; i < patches; ++i)
    for (int c = 0; c < channels; ++c) {
      r.push_back(p.reflectance[static_cast<std::size_t>(i)] * (1.0 - 0.1 * c));
      e.push_back(p.emission[static_cast<std::size_t>(i)]);
    }
  p.channel_count = channels;
  p.reflectance = std::move(r);
  p.emission = std::move(e);
  return p;
}

}  // namespace radbake::bench
