// For every texel of a small grid, the nearest "seed" texel in Euclidean distance between texel
// centres: what edge dilation copies. Exact, in linear time: the separable distance transform of
// Felzenszwalb and Huttenlocher ("Distance Transforms of Sampled Functions", 2012), keeping the
// argument of each minimum. Ties between equally near seeds are broken deterministically.
#pragma once

#include <vector>

namespace radbake::lightmap {

// seed[y·width + x] says whether a texel is a seed. Returns per texel the index (y·width + x) of
// its nearest seed, or -1 everywhere when there is none.
std::vector<int> nearest_seed(const std::vector<bool>& seed, int width, int height);

}  // namespace radbake::lightmap
