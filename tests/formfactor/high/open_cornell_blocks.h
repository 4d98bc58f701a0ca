// The open Cornell shell with its two blocks, the scene issue 16 compared View3D on: the unit
// cube's walls without the front (z = 1), y up, each wall cut 8 × 8; a short block
// [0.5, 0.75] × [0, 0.25] × [0.125, 0.375] and a tall one [0.125, 0.375] × [0, 0.5] × [0.5, 0.75]
// standing on whole floor cells, their five faces cut into squares of 1/8 (bench/formfactor_bench.cpp's
// closed Cornell box without its front). 376 patches; the 8 floor patches under the blocks see nothing.
#pragma once

#include "ff_test_scenes.h"

namespace radbake::formfactor::testing {

inline constexpr int kOpenCornellCells = 8;

// nu × nv cells of the parallelogram (origin, u, v), appended to `s`.
inline void add_cells(FormFactorScene& s, const glm::dvec3& origin, const glm::dvec3& u, const glm::dvec3& v, int nu, int nv) {
  for (int b = 0; b < nv; ++b)
    for (int a = 0; a < nu; ++a)
      s.patches.push_back(
          make_patch(parallelogram(origin + (double(a) / nu) * u + (double(b) / nv) * v, u / double(nu), v / double(nv))));
}

inline void add_cornell_block(FormFactorScene& s, double x0, double x1, double z0, double z1, double h) {
  const double step = 1.0 / kOpenCornellCells;
  const int nx = static_cast<int>((x1 - x0) / step + 0.5), nz = static_cast<int>((z1 - z0) / step + 0.5),
            ny = static_cast<int>(h / step + 0.5);
  add_cells(s, {x0, h, z0}, {0, 0, z1 - z0}, {x1 - x0, 0, 0}, nz, nx);  // top, +y
  add_cells(s, {x0, 0, z0}, {0, 0, z1 - z0}, {0, h, 0}, nz, ny);        // −x
  add_cells(s, {x1, 0, z0}, {0, h, 0}, {0, 0, z1 - z0}, ny, nz);        // +x
  add_cells(s, {x0, 0, z0}, {0, h, 0}, {x1 - x0, 0, 0}, ny, nx);        // −z
  add_cells(s, {x0, 0, z1}, {x1 - x0, 0, 0}, {0, h, 0}, nx, ny);        // +z
}

// Walls in the order floor, ceiling, x = 0, x = 1, back (z = 0), 64 patches each; then the blocks.
inline FormFactorScene open_cornell_with_blocks() {
  FormFactorScene s;
  const int k = kOpenCornellCells;
  add_cells(s, {0, 0, 0}, {0, 0, 1}, {1, 0, 0}, k, k);  // floor y = 0, +y
  add_cells(s, {0, 1, 0}, {1, 0, 0}, {0, 0, 1}, k, k);  // ceiling, −y
  add_cells(s, {0, 0, 0}, {0, 1, 0}, {0, 0, 1}, k, k);  // x = 0, +x
  add_cells(s, {1, 0, 0}, {0, 0, 1}, {0, 1, 0}, k, k);  // x = 1, −x
  add_cells(s, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, k, k);  // back z = 0, +z
  add_cornell_block(s, 0.5, 0.75, 0.125, 0.375, 0.25);  // short
  add_cornell_block(s, 0.125, 0.375, 0.5, 0.75, 0.5);   // tall
  return s;
}

}  // namespace radbake::formfactor::testing
