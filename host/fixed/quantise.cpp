#include "fixed/quantise.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace radbake {

std::uint16_t quantise_reflectance(double rho) {
  const double q = std::nearbyint(rho * kReflectanceOneQ16);
  return static_cast<std::uint16_t>(std::min(q, static_cast<double>(kReflectanceMaxQ16)));
}

// The largest binary point (≤ kColumnShiftMax) at which the column's largest factor still rounds
// into `bits` bits: relative precision for small factors, whatever the column's magnitude. A
// factor of (nearly) 1 gets bits − 1, so that 1 itself is exact rather than clamped.
std::uint8_t column_shift(double largest, int bits) {
  const double top = std::ldexp(1.0, bits) - 0.5;
  int shift = bits - 1;
  while (shift < kColumnShiftMax && largest * std::ldexp(1.0, shift + 1) < top) ++shift;
  return static_cast<std::uint8_t>(shift);
}

namespace {

// Integer areas with Σ ≤ kAreaTotalMax; n/2 of rounding room keeps the sum under the limit.
std::vector<std::uint32_t> quantise_areas(const RadiosityProblem& p, double& scale) {
  const double total = std::accumulate(p.area.begin(), p.area.end(), 0.0);
  scale = (static_cast<double>(kAreaTotalMax) - p.patch_count) / total;
  std::vector<std::uint32_t> q(p.area.size());
  for (std::size_t i = 0; i < q.size(); ++i) {
    const double v = std::nearbyint(p.area[i] * scale);
    if (v < 1.0)
      throw std::domain_error("patch " + std::to_string(i) + " has area " + std::to_string(p.area[i]) +
                              ", below 2^-31 of the scene's total area: merge it or enlarge it");
    q[i] = static_cast<std::uint32_t>(v);
  }
  return q;
}

// One column's account, in area units × F (not yet divided by anything).
struct ColumnStats {
  double energy;         // Σ_j A_j F_ji
  double energy_error;   // Σ_j A_j (F^q_ji − F_ji)
  double zeroed_energy;  // Σ_j A_j F_ji over F_ji > 0 with F^q_ji = 0
  std::uint64_t zeroed;  // those entries
  std::uint64_t zeros;   // entries with F^q_ji = 0
};

// One column: floor every mantissa, then round up, largest remainder first, while that brings
// Σ_j A_j m_j closer to the exact Σ_j A_j F_ji 2^shift. Each mantissa stays within 1 LSB.
ColumnStats quantise_column(const RadiosityProblem& p, const std::vector<std::uint32_t>& area, int i, int bits, std::uint16_t* m,
                            std::uint8_t& shift_out) {
  const int n = p.patch_count;
  double largest = 0;
  for (int j = 0; j < n; ++j) largest = std::max(largest, p.F(j, i));
  const std::uint8_t shift = column_shift(largest, bits);
  shift_out = shift;
  const double unit = std::ldexp(1.0, shift);
  const double top = std::ldexp(1.0, bits) - 1.0;

  double exact = 0, rounded = 0;
  std::vector<std::pair<double, int>> remainders;
  remainders.reserve(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) {
    const double v = std::min(p.F(j, i) * unit, top);
    const double floor_v = std::floor(v);
    m[j] = static_cast<std::uint16_t>(floor_v);
    exact += static_cast<double>(area[j]) * p.F(j, i) * unit;
    rounded += static_cast<double>(area[j]) * floor_v;
    if (v > floor_v) remainders.emplace_back(v - floor_v, j);
  }
  std::stable_sort(remainders.begin(), remainders.end(), [](auto& a, auto& b) { return a.first > b.first; });
  for (const auto& [fraction, j] : remainders) {
    const double deficit = exact - rounded;
    if (deficit < 0.5 * area[j]) continue;  // rounding up would overshoot more than it fixes
    if (m[j] >= top) continue;
    ++m[j];
    rounded += area[j];
  }
  ColumnStats stats{exact / unit, (rounded - exact) / unit, 0, 0, 0};
  for (int j = 0; j < n; ++j) {
    if (m[j] != 0) continue;
    ++stats.zeros;
    if (p.F(j, i) == 0) continue;
    ++stats.zeroed;
    stats.zeroed_energy += static_cast<double>(area[j]) * p.F(j, i);
  }
  return stats;
}

void check_options(const QuantiseOptions& o) {
  if (o.form_factor_bits < 1 || o.form_factor_bits > 16)
    throw std::invalid_argument("form-factor bits " + std::to_string(o.form_factor_bits) + " is not in 1..16");
  if (o.radiosity_bits < 8 || o.radiosity_bits > kRadiosityBoundBitsMax)
    throw std::invalid_argument("radiosity bits " + std::to_string(o.radiosity_bits) + " is not in 8.." +
                                std::to_string(kRadiosityBoundBitsMax));
}

}  // namespace

double QuantisedScene::form_factor(int i, int j) const {
  return std::ldexp(static_cast<double>(mantissa[static_cast<std::size_t>(j) * patch_count + i]), -shift[j]);
}

QuantisedScene quantise(const RadiosityProblem& p, const QuantiseOptions& options) {
  p.validate();
  check_options(options);
  if (p.patch_count > 0xFFFF)
    throw std::domain_error(std::to_string(p.patch_count) + " patches: a target addresses at most 65535");

  QuantisedScene q;
  const int n = p.patch_count;
  const int channels = p.channel_count;
  q.patch_count = static_cast<std::uint16_t>(n);
  q.channel_count = static_cast<std::uint8_t>(channels);
  q.form_factor_bits = options.form_factor_bits;
  q.radiosity_bits = options.radiosity_bits;
  q.area = quantise_areas(p, q.area_scale);

  q.mantissa.resize(static_cast<std::size_t>(n) * n);
  q.shift.resize(static_cast<std::size_t>(n));
  double energy = 0, error = 0, abs_error = 0, zeroed_energy = 0;
  std::uint64_t zeros = 0;
  for (int i = 0; i < n; ++i) {
    const ColumnStats s = quantise_column(p, q.area, i, options.form_factor_bits,
                                          q.mantissa.data() + static_cast<std::size_t>(i) * n, q.shift[i]);
    q.max_column_energy_error = std::max(q.max_column_energy_error, std::abs(s.energy_error) / q.area[i]);
    q.zeroed_form_factors += s.zeroed;
    energy += s.energy;
    error += s.energy_error;
    abs_error += std::abs(s.energy_error);
    zeroed_energy += s.zeroed_energy;
    zeros += s.zeros;
  }
  // A scene whose patches see nothing carries no energy: nothing to lose either.
  q.energy_error_fraction = energy > 0 ? error / energy : 0.0;
  q.energy_error_abs_fraction = energy > 0 ? abs_error / energy : 0.0;
  q.zeroed_energy_fraction = energy > 0 ? zeroed_energy / energy : 0.0;
  q.zero_fraction = static_cast<double>(zeros) / (static_cast<double>(n) * n);

  q.reflectance.resize(p.reflectance.size());
  for (std::size_t k = 0; k < p.reflectance.size(); ++k) {
    q.reflectance[k] = quantise_reflectance(p.reflectance[k]);
    q.max_reflectance_error = std::max(q.max_reflectance_error, std::abs(q.reflectance[k] / 65536.0 - p.reflectance[k]));
  }

  // The radiosity bound, from the quantised values the target will actually use.
  double gain = 0, e_max = 0;
  for (int i = 0; i < n; ++i) {
    double row = 0;
    for (int j = 0; j < n; ++j) row += q.form_factor(i, j);
    q.max_row_sum = std::max(q.max_row_sum, row);
    for (int c = 0; c < channels; ++c) {
      const std::size_t k = static_cast<std::size_t>(i) * channels + c;
      gain = std::max(gain, q.reflectance[k] / 65536.0 * row);
      e_max = std::max(e_max, p.emission[k]);
    }
  }
  if (gain >= 1.0)
    throw std::domain_error("reflectance × quantised row sum reaches " + std::to_string(gain) +
                            ": the solve could diverge (lower the reflectance or check the form factors)");
  q.radiosity_bound = e_max / (1.0 - gain);
  q.radiosity_scale = e_max > 0 ? std::ldexp(1.0, options.radiosity_bits) / q.radiosity_bound : 1.0;

  q.emission.resize(p.emission.size());
  double emitted = 0, zeroed = 0;
  for (std::size_t k = 0; k < p.emission.size(); ++k) {
    q.emission[k] = static_cast<std::uint32_t>(std::nearbyint(p.emission[k] * q.radiosity_scale));
    const double power = p.emission[k] * p.area[k / static_cast<std::size_t>(channels)];
    emitted += power;
    if (q.emission[k] == 0 && p.emission[k] > 0) {
      ++q.zeroed_emitters;
      zeroed += power;
    }
  }
  q.zeroed_emission_fraction = emitted > 0 ? zeroed / emitted : 0;
  return q;
}

RadiosityProblem dequantise(const QuantisedScene& q) {
  RadiosityProblem p;
  const int n = q.patch_count;
  p.patch_count = n;
  p.channel_count = q.channel_count;
  p.area.assign(q.area.begin(), q.area.end());
  p.form_factors.resize(static_cast<std::size_t>(n) * n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) p.form_factors[static_cast<std::size_t>(i) * n + j] = q.form_factor(i, j);
  p.reflectance.resize(q.reflectance.size());
  for (std::size_t k = 0; k < q.reflectance.size(); ++k) p.reflectance[k] = q.reflectance[k] / 65536.0;
  p.emission.assign(q.emission.begin(), q.emission.end());
  return p;
}

}  // namespace radbake
