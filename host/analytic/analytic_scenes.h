// Scenes whose form factors are known exactly, for tests, benchmarks and the demo.
#pragma once

#include <cstdint>
#include <vector>

#include "problem/radiosity_problem.h"

namespace radbake {

// The inside of a sphere cut into patches of the given areas: F_ij = A_j / A_total for every i
// (including i = j: a patch of a sphere sees itself). Closed: every row sums to 1.
// reflectance and emission are per patch and channel ([patch · channels + channel]).
RadiosityProblem sphere_enclosure(std::vector<double> area, int channel_count, std::vector<double> reflectance,
                                  std::vector<double> emission);

// Its exact solution: with M = Σ A_j B_j / A_total, M = Ē / (1 − ρ̄) per channel (Ē, ρ̄ the
// area-weighted means of E and ρ), and B_i = E_i + ρ_i M.
std::vector<double> sphere_enclosure_exact(const RadiosityProblem& sphere);

// A unit cube seen from inside, one patch per face (0 −x, 1 +x, 2 −y, 3 +y, 4 −z, 5 +z), with
// Howell's exact factors: opposite faces 0.199824896, adjacent faces 0.200043776.
RadiosityProblem cube_room(int channel_count, std::vector<double> reflectance, std::vector<double> emission);

// A small open scene with unequal areas, unequal reflectances and row sums between 0.5 and 0.95,
// reciprocal (A_i F_ij = A_j F_ji) and with F_ii = 0, drawn deterministically from the seed.
RadiosityProblem asymmetric_scene(int patch_count, int channel_count, std::uint32_t seed);

// A closed scene with structure: every row of F sums to 1 and A_i F_ij = A_j F_ji, both to
// rounding, with F_ii = 0 and a fifth of the pairs hidden from each other. Built as a symmetric
// G = A_i F_ij scaled (symmetric Sinkhorn) until its rows sum to the areas. Uniform reflectance,
// a few emitters. For convergence measurements, where a sphere (rank one) would be too easy.
RadiosityProblem closed_reciprocal_scene(int patch_count, double reflectance, std::uint32_t seed);

}  // namespace radbake
