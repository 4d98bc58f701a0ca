// Rooms built from axis-aligned rectangles, with the exact factors of Howell's corner sums
// (host/formfactor/exact/axis_rectangles.h), as radiosity problems: closed or open scenes whose
// form factors carry no method error, so what a stability test measures is the solver's alone.
#pragma once

#include <cstddef>
#include <vector>

#include "formfactor/exact/axis_rectangles.h"
#include "problem/radiosity_problem.h"

namespace radbake::stability {

using formfactor::exact::AxisRectangle;

// The rectangle cut at the given interior positions along u and along v (each list ascending and
// strictly inside the interval), cells in u-major order.
void cut_rectangle(const AxisRectangle& r, const std::vector<double>& u_cuts, const std::vector<double>& v_cuts,
                   std::vector<AxisRectangle>& out);

// The same, into nu × nv equal cells.
void cut_into_grid(const AxisRectangle& r, int nu, int nv, std::vector<AxisRectangle>& out);

// The six faces of the cube [0, side]³ facing inwards, in the order −x, +x, −y, +y, −z (floor),
// +z (ceiling). With an integer side, grids of unit cells have corners on integers, so cells in
// the same relative position get bit-identical pair geometry (rectangle_problem reuses those).
std::vector<AxisRectangle> cube_faces(double side);

// cube_faces(cells), each face cut into cells × cells unit cells; cell (a, b) of face f (a along the
// face's u, b along v) is patch cube_cell(cells, f, a, b).
std::vector<AxisRectangle> cube_cells(int cells);
inline std::size_t cube_cell(int cells, int face, int a, int b) {
  return static_cast<std::size_t>((face * cells + a) * cells + b);
}

// One channel: F_ij = G_ij / A_i with G_ij = A_i F_ij = A_j F_ji computed once per unordered
// pair (reciprocal to the last bit), F_ii = 0; uniform reflectance, emission per patch. Pairs in
// the same relative position (the same translation of both) are computed once.
RadiosityProblem rectangle_problem(const std::vector<AxisRectangle>& patches, double reflectance, std::vector<double> emission);

// max_i |Σ_j F_ij − 1|: how closed the room is (0 up to rounding for a closed one).
double closure_error(const RadiosityProblem& problem);

}  // namespace radbake::stability
