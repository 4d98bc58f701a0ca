// From a double-precision radiosity problem to the integers a target solves, and back.
//
// The host knows the scene, so it picks every scale (DESIGN.md §3):
//  - form factors: one column per shooter i (F_ji for all receivers j), `form_factor_bits`-bit
//    mantissas with the column's own binary point (block floating point). Rounding conserves the
//    energy the column carries, Σ_j A_j F_ji (what patch i's unit unshot radiosity delivers), as
//    closely as integers allow, instead of rounding each entry alone;
//  - reflectance: Q0.16, nearest representable value below 1;
//  - area: integer units with the scene's total at most kAreaTotalMax, every patch at least one;
//  - radiosity: the bound B ≤ E_max / (1 − max_i ρ_i·r_i), r_i the quantised row sum, maps to
//    2^radiosity_bits LSB, so the solve cannot reach the saturation ceiling.
#pragma once

#include <cstdint>
#include <vector>

#include "radbake/fixed_point.h"
#include "problem/radiosity_problem.h"

namespace radbake {

struct QuantiseOptions {
  int form_factor_bits = 16;                    // 1..16
  int radiosity_bits = kRadiosityBoundBitsMax;  // 8..30: LSBs spent on the radiosity bound
};

struct QuantisedScene {
  std::uint16_t patch_count = 0;
  std::uint8_t channel_count = 0;
  std::vector<std::uint32_t> area;         // [patch], area units
  std::vector<std::uint16_t> reflectance;  // [patch · channels + channel], Q0.16
  std::vector<std::uint32_t> emission;     // [patch · channels + channel], LSB
  std::vector<std::uint16_t> mantissa;     // column-major: mantissa[i · n + j] holds F_ji
  std::vector<std::uint8_t> shift;         // [column]

  double radiosity_scale = 0;  // LSB per unit of the scene's radiosity
  double area_scale = 0;       // area units per unit of the scene's area
  int form_factor_bits = 0;
  int radiosity_bits = 0;

  // What quantisation cost, for reports. The energy the columns carry is C = Σ_i Σ_j A_j F_ji
  // (A the quantised areas; what every patch's unit unshot radiosity delivers, summed), C^q the
  // same with the quantised factors.
  double radiosity_bound = 0;             // E_max / (1 − max ρ·r), scene units
  double max_row_sum = 0;                 // of the quantised F
  double max_column_energy_error = 0;     // max_i |Σ_j A_j (F^q_ji − F_ji)| / A_i
  double max_reflectance_error = 0;       // max |ρ^q − ρ|
  std::uint64_t zeroed_form_factors = 0;  // entries > 0 that quantised to 0
  double energy_error_fraction = 0;       // (C^q − C) / C: > 0 created, < 0 lost
  double energy_error_abs_fraction = 0;   // Σ_i |Σ_j A_j (F^q_ji − F_ji)| / C: no cancelling between columns
  double zeroed_energy_fraction = 0;      // Σ A_j F_ji over entries that quantised to 0, / C
  double zero_fraction = 0;               // of the n² quantised entries, those that are 0 (what zero runs save)
  // Emission below half an LSB rounds to 0: such an emitter is gone from the solve. Counted, with
  // the share of the emitted power (Σ A·E over channels) it carried, so a report can say so.
  std::uint32_t zeroed_emitters = 0;    // patch-channels with E > 0 that quantised to 0
  double zeroed_emission_fraction = 0;  // their Σ A·E / the scene's Σ A·E

  FormFactorColumn column(std::uint16_t shooter) const {
    return {mantissa.data() + static_cast<std::size_t>(shooter) * patch_count, shift[shooter]};
  }
  double form_factor(int i, int j) const;  // the quantised F_ij as a double, exactly
};

// Q0.16 reflectance: the nearest representable value, at most kReflectanceMaxQ16 (below 1).
std::uint16_t quantise_reflectance(double rho);

// The largest binary point (≤ kColumnShiftMax) at which a column's or row's largest factor still
// rounds into `bits` bits.
std::uint8_t column_shift(double largest, int bits);

// Throws std::invalid_argument for a malformed problem or options (naming what is wrong), and
// std::domain_error when the scene cannot be represented: more than 65535 patches, a patch too
// small against the scene's total area, or ρ_i·r_i ≥ 1 (the solve could diverge).
QuantisedScene quantise(const RadiosityProblem& problem, const QuantiseOptions& options = {});

// The quantised inputs as exact doubles in the target's units (radiosity in LSB, area in area
// units): a double-precision solve of this problem is what the fixed-point core approximates.
RadiosityProblem dequantise(const QuantisedScene& scene);

}  // namespace radbake
