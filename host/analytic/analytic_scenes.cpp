#include "analytic/analytic_scenes.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace radbake {

RadiosityProblem sphere_enclosure(std::vector<double> area, int channel_count, std::vector<double> reflectance,
                                  std::vector<double> emission) {
  RadiosityProblem p;
  p.patch_count = static_cast<int>(area.size());
  p.channel_count = channel_count;
  double total = 0;
  for (double a : area) total += a;
  p.form_factors.resize(area.size() * area.size());
  for (std::size_t i = 0; i < area.size(); ++i)
    for (std::size_t j = 0; j < area.size(); ++j) p.form_factors[i * area.size() + j] = area[j] / total;
  p.area = std::move(area);
  p.reflectance = std::move(reflectance);
  p.emission = std::move(emission);
  p.validate();
  return p;
}

std::vector<double> sphere_enclosure_exact(const RadiosityProblem& s) {
  const int n = s.patch_count;
  const int channels = s.channel_count;
  double total = 0;
  for (double a : s.area) total += a;
  std::vector<double> b(s.emission.size());
  for (int c = 0; c < channels; ++c) {
    double mean_e = 0, mean_rho = 0;
    for (int i = 0; i < n; ++i) {
      mean_e += s.area[i] * s.E(i, c) / total;
      mean_rho += s.area[i] * s.rho(i, c) / total;
    }
    const double mean_b = mean_e / (1.0 - mean_rho);
    for (int i = 0; i < n; ++i) b[static_cast<std::size_t>(i) * channels + c] = s.E(i, c) + s.rho(i, c) * mean_b;
  }
  return b;
}

RadiosityProblem cube_room(int channel_count, std::vector<double> reflectance, std::vector<double> emission) {
  constexpr double kOpposite = 0.199824896;  // Howell: unit squares facing at distance 1
  constexpr double kAdjacent = 0.200043776;  // Howell: unit squares sharing an edge at 90°
  RadiosityProblem p;
  p.patch_count = 6;
  p.channel_count = channel_count;
  p.area.assign(6, 1.0);
  p.form_factors.resize(36);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      p.form_factors[static_cast<std::size_t>(i) * 6 + j] = i == j ? 0.0 : (i / 2 == j / 2 ? kOpposite : kAdjacent);
  p.reflectance = std::move(reflectance);
  p.emission = std::move(emission);
  p.validate();
  return p;
}

RadiosityProblem asymmetric_scene(int n, int channels, std::uint32_t seed) {
  if (n < 2) throw std::invalid_argument("asymmetric_scene: need at least two patches");
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  RadiosityProblem p;
  p.patch_count = n;
  p.channel_count = channels;
  p.area.resize(n);
  for (double& a : p.area) a = 0.2 + 3.0 * unit(rng);

  // G_ij = A_i F_ij is symmetric; draw it, then scale so that the largest row sum is 0.95.
  std::vector<double> g(static_cast<std::size_t>(n) * n, 0.0);
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const double v = unit(rng) < 0.2 ? 0.0 : unit(rng) * p.area[i] * p.area[j];
      g[static_cast<std::size_t>(i) * n + j] = g[static_cast<std::size_t>(j) * n + i] = v;
    }
  double max_row = 0;
  for (int i = 0; i < n; ++i) {
    double row = 0;
    for (int j = 0; j < n; ++j) row += g[static_cast<std::size_t>(i) * n + j] / p.area[i];
    max_row = std::max(max_row, row);
  }
  p.form_factors.resize(g.size());
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      p.form_factors[static_cast<std::size_t>(i) * n + j] = 0.95 * g[static_cast<std::size_t>(i) * n + j] / (p.area[i] * max_row);

  p.reflectance.resize(static_cast<std::size_t>(n) * channels);
  p.emission.assign(static_cast<std::size_t>(n) * channels, 0.0);
  for (double& r : p.reflectance) r = 0.1 + 0.8 * unit(rng);
  for (int c = 0; c < channels; ++c) p.emission[c] = 1.0 + c;     // patch 0 emits
  p.emission[static_cast<std::size_t>(n - 1) * channels] = 0.25;  // a dim second emitter
  p.validate();
  return p;
}

RadiosityProblem closed_reciprocal_scene(int n, double reflectance, std::uint32_t seed) {
  if (n < 3) throw std::invalid_argument("closed_reciprocal_scene: need at least three patches");
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  RadiosityProblem p;
  p.patch_count = n;
  p.channel_count = 1;
  p.area.resize(static_cast<std::size_t>(n));
  for (double& a : p.area) a = 0.5 + unit(rng);
  const auto at = [n](int i, int j) { return static_cast<std::size_t>(i) * n + j; };
  std::vector<double> g(static_cast<std::size_t>(n) * n, 0.0);
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      // Nearby patches (in index) see more of each other: structure Jacobi has to propagate.
      const double near = 1.0 / (1.0 + std::abs(i - j));
      g[at(i, j)] = g[at(j, i)] = unit(rng) < 0.2 ? 0.0 : near * unit(rng);
    }
  // Symmetric Sinkhorn: g_ij ← g_ij · s_i · s_j with s_i = sqrt(A_i / row_i) converges to rows = A.
  std::vector<double> s(static_cast<std::size_t>(n));
  for (int sweep = 0; sweep < 2000; ++sweep) {
    double worst = 0;
    for (int i = 0; i < n; ++i) {
      double row = 0;
      for (int j = 0; j < n; ++j) row += g[at(i, j)];
      s[static_cast<std::size_t>(i)] = std::sqrt(p.area[static_cast<std::size_t>(i)] / row);
      worst = std::max(worst, std::abs(row / p.area[static_cast<std::size_t>(i)] - 1));
    }
    if (worst < 1e-14) break;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) g[at(i, j)] *= s[static_cast<std::size_t>(i)] * s[static_cast<std::size_t>(j)];
  }
  p.form_factors.resize(g.size());
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) p.form_factors[at(i, j)] = g[at(i, j)] / p.area[static_cast<std::size_t>(i)];
  p.reflectance.assign(static_cast<std::size_t>(n), reflectance);
  p.emission.assign(static_cast<std::size_t>(n), 0.0);
  p.emission[0] = 10.0;
  p.emission[static_cast<std::size_t>(n) / 3] = 5.0;
  p.validate();
  return p;
}

}  // namespace radbake
