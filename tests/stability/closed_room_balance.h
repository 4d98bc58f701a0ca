// The energy account of a fixed-point solve in a closed room with one uniform reflectance: what
// the shots delivered, what is still unshot and what sits below one LSB, against the total the
// room must reach. One channel; units are the target's (LSB · area units).
//
// Derivation. Shot k takes shooter i_k's unshot radiosity u_k and gives receiver j exactly
// x_jk = ρ F^q_{j,i_k} u_k (ρ = ρ^q, F^q the quantised column); the core adds round(x_jk + carry)
// after taking x_jk to 2^-16 LSB, so over the solve Σ_k δ_jk = Σ_k x_jk − carry_j + η_j with
// |η_j| ≤ 2^-17 LSB per update. With c_i = Σ_j A_j F^q_ji / A_i (the energy column i carries),
// P = Σ A B, U_0 the emitted power, U_f the unshot power, R = Σ A·carry (reported residue) and
// X = Σ_k A u_k = P − U_f (each patch's B is what it shot plus what it still holds):
//     P = U_0 + ρ Σ_k c_k A u_k − R + H,   |H| ≤ shots · Σ A · 2^-17
//     (1 − ρ) P = U_0 − ρ U_f − R + H + ρ Σ_k (c_k − 1) A u_k
// so |(1 − ρ) P − (U_0 − ρ U_f − R)| ≤ H + ρ ε X with ε = max_i |c_i − 1|.
// The exact solution B* of the same quantised problem obeys (1 − ρ) P* = U_0 + ρ Σ_i (c_i − 1) A_i B*_i,
// so the unshot power the direct solve says is missing, ((1 − ρ)(P* − P) − R) / ρ, equals U_f within
// (H + ρ ε (P* + X)) / ρ.
#pragma once

#include <cstdint>

#include "fixed/fixed_solve.h"

namespace radbake::stability {

struct ClosedRoomBalance {
  double rho = 0;              // ρ^q
  double power = 0;            // P = Σ A B, fixed point
  double emitted = 0;          // U_0
  double unshot = 0;           // U_f
  double residue = 0;          // R
  double shot_power = 0;       // X = P − U_f
  double column_spread = 0;    // ε = max_i |c_i − 1|, from the quantised columns
  double update_rounding = 0;  // bound on |H|
  double sum_rounding = 0;     // relative rounding of a sum of n powers in double, 4 n 2^-52
  // |(1 − ρ) P − (U_0 − ρ U_f − R)| and the bound H + ρ ε X it must stay under.
  double identity_gap = 0;
  double identity_bound = 0;
};

// Throws std::invalid_argument unless the scene has one channel and one reflectance.
ClosedRoomBalance closed_room_balance(const QuantisedScene& scene, const FixedSolveResult& solve);

// The unshot fraction the exact total P* (same quantised problem, LSB · area) says is missing,
// ((1 − ρ)(P* − P) − R) / (ρ U_0), and the bound on its distance from the reported one.
struct MissingEnergy {
  double implied_unshot_fraction = 0;
  double bound = 0;
};
MissingEnergy missing_energy(const ClosedRoomBalance& balance, double exact_power, double exact_power_error);

}  // namespace radbake::stability
