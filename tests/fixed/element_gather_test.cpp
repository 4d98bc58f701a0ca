// The final gather in integers (firmware/solver/gather.h via fixed/element_gather.h) against the
// same sum in double precision: rounding to the nearest LSB, saturation counted at the ceiling,
// and the two-level invariant that a patch's elements average to the patch.
#include "fixed/element_gather.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "solver/gather.h"

namespace radbake {
namespace {

QuantisedRows one_row(std::vector<std::uint16_t> mantissas, std::uint8_t shift, std::uint16_t rho, std::uint32_t emission) {
  QuantisedRows q;
  q.element_count = 1;
  q.patch_count = static_cast<std::uint16_t>(mantissas.size());
  q.channel_count = 1;
  q.mantissa = std::move(mantissas);
  q.shift = {shift};
  q.reflectance = {rho};
  q.emission = {emission};
  return q;
}

TEST(ElementGather, RoundsTheGatheredRadiosityToTheNearestLsb) {
  // ρ = ½, F = ½, B_s = 3: 0.75 LSB gathered, rounded to 1; B_s = 1: 0.25, rounded to 0.
  const QuantisedRows q = one_row({1}, 1, 0x8000, 7);
  EXPECT_EQ(gather_fixed(q, {3}).radiosity_lsb, std::vector<std::uint32_t>{8});
  EXPECT_EQ(gather_fixed(q, {1}).radiosity_lsb, std::vector<std::uint32_t>{7});
  // Exactly ½ LSB rounds up: ρ = ½, F = 1, B_s = 1.
  EXPECT_EQ(gather_fixed(one_row({1}, 0, 0x8000, 0), {1}).radiosity_lsb, std::vector<std::uint32_t>{1});
}

TEST(ElementGather, MatchesDoublePrecisionWithinHalfAnLsbOverTheEmissionRange) {
  std::mt19937 random(7);
  const int n = 300, elements = 50;
  QuantisedRows q;
  q.element_count = elements;
  q.patch_count = n;
  q.channel_count = 3;
  std::uniform_real_distribution<double> f(0.0, 1.0);
  for (int e = 0; e < elements; ++e) {
    std::vector<double> row(n);
    double sum = 0;
    for (double& v : row) sum += (v = f(random) < 0.3 ? 0.0 : f(random));
    double largest = 0;
    for (double& v : row) largest = std::max(largest, v /= sum);
    const std::uint8_t shift = column_shift(largest, 16);
    q.shift.push_back(shift);
    for (double v : row) q.mantissa.push_back(static_cast<std::uint16_t>(std::nearbyint(std::ldexp(v, shift))));
    for (int c = 0; c < 3; ++c) {
      q.reflectance.push_back(quantise_reflectance(0.999));
      q.emission.push_back(e % 7 == 0 ? 1'000'000u : 0u);
    }
  }
  // Patch radiosities over six decades (the 10^6 emission range), below the radiosity bound.
  std::vector<std::uint32_t> b;
  for (int k = 0; k < n * 3; ++k) b.push_back(static_cast<std::uint32_t>(std::pow(10.0, 6.0 * f(random)) * 900.0));
  const GatherResult fixed = gather_fixed(q, b);
  const std::vector<double> exact = gather_double(q, b);
  EXPECT_EQ(fixed.saturations, 0u);
  for (std::size_t k = 0; k < exact.size(); ++k) EXPECT_LE(std::abs(fixed.radiosity_lsb[k] - exact[k]), 0.5 + 1e-4) << k;
}

TEST(ElementGather, ClampsAtTheCeilingAndCountsIt) {
  // ρ 0.999 of a factor-1 row from a patch at the ceiling, plus emission: above it.
  const QuantisedRows q = one_row({1u << 15}, 15, quantise_reflectance(0.999), kRadiosityCeiling / 2);
  const GatherResult r = gather_fixed(q, {kRadiosityCeiling});
  EXPECT_EQ(r.radiosity_lsb, std::vector<std::uint32_t>{kRadiosityCeiling});
  EXPECT_EQ(r.saturations, 1u);
}

TEST(ElementGather, RefusesAFactorAboveOneAndPiecesOutOfOrder) {
  EXPECT_THROW(gather_fixed(one_row({3}, 1, 0x8000, 0), {1}), std::runtime_error);
  const std::vector<std::uint32_t> b = {5, 6};
  const fw::GatherSource source{b.data(), 2, 1};
  fw::GatherAccumulator acc{};
  fw::gather_begin(acc, 4);
  const std::uint16_t m[2] = {1, 2};
  EXPECT_EQ(fw::gather_add(acc, source, 1, m, 1), fw::GatherError::out_of_order);  // must start at 0
  EXPECT_EQ(fw::gather_add(acc, source, 0, m, 1), fw::GatherError::none);
  EXPECT_EQ(fw::gather_add(acc, source, 1, m, 2), fw::GatherError::out_of_order);  // past the patches
  std::uint32_t out = 0, saturations = 0;
  const std::uint16_t rho = 0x8000;
  const std::uint32_t emission = 0;
  EXPECT_EQ(fw::gather_finish(acc, source, &rho, &emission, &out, &saturations), fw::GatherError::incomplete);
  EXPECT_EQ(fw::gather_add(acc, source, 1, m + 1, 1), fw::GatherError::none);
  EXPECT_EQ(fw::gather_finish(acc, source, &rho, &emission, &out, &saturations), fw::GatherError::none);
  EXPECT_EQ(out, 1u);  // ½ · (5/16 + 12/16) = 0.53 → 1
}

TEST(ElementGather, QuantisingScalesRowsAboveOneAndKeepsMaterials) {
  const std::vector<double> rows = {0.7, 0.5, 0.2, 0.1};  // two elements of two patches; the first sums to 1.2
  const std::vector<double> rho = {0.5, 0.25}, emission = {0.0, 2.0};
  const QuantisedRows q = quantise_rows({.element_count = 2,
                                         .patch_count = 2,
                                         .channel_count = 1,
                                         .rows = rows,
                                         .reflectance = rho,
                                         .emission = emission,
                                         .radiosity_scale = 100});
  EXPECT_EQ(q.rows_scaled, 1u);
  EXPECT_NEAR(q.max_row_sum, 1.2, 1e-15);
  const double f00 = std::ldexp(q.row(0)[0], -q.shift[0]), f01 = std::ldexp(q.row(0)[1], -q.shift[0]);
  EXPECT_NEAR(f00 + f01, 1.0, 1e-4);
  EXPECT_NEAR(std::ldexp(q.row(1)[0], -q.shift[1]), 0.2, 1e-5);
  EXPECT_EQ(q.reflectance, (std::vector<std::uint16_t>{0x8000, 0x4000}));
  EXPECT_EQ(q.emission, (std::vector<std::uint32_t>{0, 200}));
  const std::vector<double> negative = {-0.1, 0.0, 0.0, 0.0};
  EXPECT_THROW(quantise_rows({.element_count = 2,
                              .patch_count = 2,
                              .channel_count = 1,
                              .rows = negative,
                              .reflectance = rho,
                              .emission = emission,
                              .radiosity_scale = 100}),
               std::invalid_argument);
}

}  // namespace
}  // namespace radbake
