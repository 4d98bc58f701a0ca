#include "stability/closed_room_balance.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace radbake::stability {

ClosedRoomBalance closed_room_balance(const QuantisedScene& q, const FixedSolveResult& f) {
  if (q.channel_count != 1) throw std::invalid_argument("closed_room_balance: one channel only");
  const int n = q.patch_count;
  for (int i = 1; i < n; ++i)
    if (q.reflectance[static_cast<std::size_t>(i)] != q.reflectance[0])
      throw std::invalid_argument("closed_room_balance: patch " + std::to_string(i) + " has another reflectance");
  ClosedRoomBalance b;
  b.rho = q.reflectance[0] / 65536.0;
  for (int i = 0; i < n; ++i) b.power += static_cast<double>(q.area[i]) * f.radiosity_lsb[i];
  b.emitted = static_cast<double>(f.report.emitted_power);
  b.unshot = static_cast<double>(f.report.unshot_power);
  b.residue = static_cast<double>(f.report.residue_q16) / 65536.0;
  b.shot_power = b.power - b.unshot;
  for (int i = 0; i < n; ++i) {
    double carried = 0;
    for (int j = 0; j < n; ++j) carried += static_cast<double>(q.area[j]) * q.form_factor(j, i);
    b.column_spread = std::max(b.column_spread, std::abs(carried / q.area[i] - 1.0));
  }
  const double area_total = std::accumulate(q.area.begin(), q.area.end(), 0.0);
  b.update_rounding = f.report.shots * area_total * std::ldexp(1.0, -17);
  // The sums above are of n terms up to 2^61: their own rounding, a few n · 2^-52 relative.
  b.sum_rounding = 4.0 * n * std::ldexp(1.0, -52);
  const double summation = b.sum_rounding * (b.power + b.emitted);
  b.identity_gap = std::abs((1 - b.rho) * b.power - (b.emitted - b.rho * b.unshot - b.residue));
  b.identity_bound = b.update_rounding + b.rho * b.column_spread * b.shot_power + summation;
  return b;
}

MissingEnergy missing_energy(const ClosedRoomBalance& b, double exact_power, double exact_power_error) {
  MissingEnergy m;
  const double denominator = b.rho * b.emitted;
  m.implied_unshot_fraction = ((1 - b.rho) * (exact_power - b.power) - b.residue) / denominator;
  const double summation = (1 - b.rho) * b.sum_rounding * (exact_power + b.power) + b.sum_rounding * b.emitted;
  m.bound = (b.update_rounding + b.rho * b.column_spread * (exact_power + b.shot_power) + (1 - b.rho) * exact_power_error +
             summation) /
            denominator;
  return m;
}

}  // namespace radbake::stability
