// The host's choice of integers: every scale, every rounding and every refusal.
#include "fixed/quantise.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "analytic/analytic_scenes.h"

namespace radbake {
namespace {

TEST(Quantise, ReflectanceIsNearestQ16AndStaysBelowOne) {
  RadiosityProblem p = cube_room(1, {0.0, 0.5, 0.9, 0.999, 0.99999, 0.999999}, std::vector<double>(6, 1.0));
  const QuantisedScene q = quantise(p);
  EXPECT_EQ(q.reflectance[0], 0);
  EXPECT_EQ(q.reflectance[1], 32768);
  EXPECT_EQ(q.reflectance[2], 58982);  // 0.9 · 65536 = 58982.4
  EXPECT_EQ(q.reflectance[3], 65470);  // 65470.464
  EXPECT_EQ(q.reflectance[4], 65535);  // 65535.34
  EXPECT_EQ(q.reflectance[5], 65535);  // 65535.93 would round to 1.0: the largest value below it
  EXPECT_LE(q.max_reflectance_error, 1.0 / 65536);
}

TEST(Quantise, ReflectanceOfOneOrMoreIsRefusedByName) {
  for (double rho : {1.0, 1.5}) {
    RadiosityProblem p = cube_room(1, std::vector<double>(6, 0.5), std::vector<double>(6, 1.0));
    p.reflectance[4] = rho;
    try {
      quantise(p);
      FAIL() << "reflectance " << rho << " was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("patch 4 channel 0 has reflectance"), std::string::npos) << e.what();
    }
  }
}

TEST(Quantise, ColumnsKeepEveryMantissaWithinOneLsbAndConserveTheirEnergy) {
  const RadiosityProblem p = asymmetric_scene(12, 1, 7);
  for (int bits : {8, 12, 16}) {
    const QuantisedScene q = quantise(p, {bits, 30});
    for (int i = 0; i < p.patch_count; ++i) {
      const int shift = q.shift[i];
      double largest = 0, exact = 0, rounded = 0, heaviest = 0;
      for (int j = 0; j < p.patch_count; ++j) {
        const double m = q.mantissa[static_cast<std::size_t>(i) * p.patch_count + j];
        const double v = std::ldexp(p.F(j, i), shift);
        EXPECT_LT(std::abs(m - v), 1.0) << "bits " << bits << " F(" << j << "," << i << ")";
        EXPECT_LT(m, std::ldexp(1.0, bits));
        largest = std::max(largest, v);
        exact += q.area[j] * v;
        rounded += q.area[j] * m;
        heaviest = std::max(heaviest, static_cast<double>(q.area[j]));
      }
      // The binary point is the finest at which the largest factor still fits the bits.
      if (largest > 0 && shift < kColumnShiftMax) {
        EXPECT_GE(2 * largest, std::ldexp(1.0, bits) - 0.5) << bits;
      }
      // Greedy rounding leaves the carried energy within half the heaviest receiver's weight.
      EXPECT_LE(std::abs(exact - rounded), 0.5 * heaviest) << "bits " << bits << " column " << i;
    }
  }
}

TEST(Quantise, RadiosityBoundMapsToTheChosenBits) {
  const RadiosityProblem p = asymmetric_scene(8, 3, 3);
  for (int bits : {16, 24, 30}) {
    const QuantisedScene q = quantise(p, {16, bits});
    EXPECT_NEAR(q.radiosity_bound * q.radiosity_scale, std::ldexp(1.0, bits), 1e-6 * std::ldexp(1.0, bits));
    double e_max = 0;
    for (double e : p.emission) e_max = std::max(e_max, e);
    EXPECT_GE(q.radiosity_bound, e_max);  // B ≥ E always
    for (std::size_t k = 0; k < p.emission.size(); ++k) EXPECT_NEAR(q.emission[k], p.emission[k] * q.radiosity_scale, 0.5);
  }
}

TEST(Quantise, AreasSumBelowTheLimitAndKeepTheirRatios) {
  RadiosityProblem p = asymmetric_scene(10, 1, 11);
  p.area[3] *= 1e-5;  // spans of 10^6 must survive
  const QuantisedScene q = quantise(p);
  const std::uint64_t total = std::accumulate(q.area.begin(), q.area.end(), std::uint64_t{0});
  EXPECT_LE(total, kAreaTotalMax);
  for (int i = 0; i < p.patch_count; ++i) EXPECT_NEAR(q.area[i], p.area[i] * q.area_scale, 0.5);
  EXPECT_GE(q.area[3], 1000u);
}

TEST(Quantise, RefusesWhatATargetCannotRepresent) {
  RadiosityProblem tiny = asymmetric_scene(4, 1, 5);
  tiny.area[2] = 1e-12;
  EXPECT_THROW(quantise(tiny), std::domain_error);
  const RadiosityProblem p = asymmetric_scene(4, 1, 5);
  EXPECT_THROW(quantise(p, {0, 30}), std::invalid_argument);
  EXPECT_THROW(quantise(p, {17, 30}), std::invalid_argument);
  EXPECT_THROW(quantise(p, {16, 31}), std::invalid_argument);
}

TEST(Quantise, DequantiseGivesTheExactIntegersBack) {
  const RadiosityProblem p = asymmetric_scene(6, 3, 9);
  const QuantisedScene q = quantise(p, {12, 24});
  const RadiosityProblem d = dequantise(q);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) EXPECT_EQ(d.F(i, j), std::ldexp(q.mantissa[static_cast<std::size_t>(j) * 6 + i], -q.shift[j]));
  for (std::size_t k = 0; k < q.emission.size(); ++k) {
    EXPECT_EQ(d.emission[k], q.emission[k]);
    EXPECT_EQ(d.reflectance[k] * 65536.0, q.reflectance[k]);
  }
}

// Three patches of equal area, 4-bit factors, every rounding worked by hand (column i holds F_ji;
// shifts from column_shift: the largest factor still rounding into 4 bits):
//   column 0: F_10 = 0.5, F_20 = 0.01; shift 4 (0.5·16 = 8):   8, 0.16 → 8, 0   (0.16 < ½: kept down)
//   column 1: F_01 = F_21 = 0.3; shift 5 (0.3·32 = 9.6):      9.6, 9.6 → 10, 9 (deficit 1.2: one up)
//   column 2: F_02 = 0.5, F_12 = 0.04375; shift 4:            8, 0.7 → 8, 1    (deficit 0.7: up)
// In units of A: C = 0.51 + 0.6 + 0.54375 = 1.65375; errors −0.16/16, −0.2/32, +0.3/16 =
// −0.01, −0.00625, +0.01875, sum +0.0025 (created), absolute 0.035; F_20 = 0.01 quantised to 0;
// zeros: F_00, F_20, F_11, F_22 of nine.
TEST(Quantise, TheLossReportOfAHandWorkedProblem) {
  RadiosityProblem p;
  p.patch_count = 3;
  p.channel_count = 1;
  p.area = {1.0, 1.0, 1.0};
  p.form_factors = {0.0,  0.3, 0.5,      //
                    0.5,  0.0, 0.04375,  //
                    0.01, 0.3, 0.0};
  p.reflectance = {0.5, 0.5, 0.5};
  p.emission = {1.0, 0.0, 0.0};
  const QuantisedScene q = quantise(p, {4, 30});
  ASSERT_EQ(q.shift, (std::vector<std::uint8_t>{4, 5, 4}));
  ASSERT_EQ(q.mantissa, (std::vector<std::uint16_t>{0, 8, 0, 10, 0, 9, 8, 1, 0}));
  const double c = 1.65375;
  EXPECT_NEAR(q.energy_error_fraction, 0.0025 / c, 1e-12);
  EXPECT_NEAR(q.energy_error_abs_fraction, 0.035 / c, 1e-12);
  EXPECT_NEAR(q.zeroed_energy_fraction, 0.01 / c, 1e-12);
  EXPECT_EQ(q.zero_fraction, 4.0 / 9.0);
  EXPECT_EQ(q.zeroed_form_factors, 1u);
  EXPECT_NEAR(q.max_column_energy_error, 0.01875, 1e-12);
}

// On a larger scene, the report recomputed from the quantised matrix itself.
TEST(Quantise, TheLossReportAgreesWithTheQuantisedMatrix) {
  const RadiosityProblem p = closed_reciprocal_scene(60, 0.5, 4);
  for (int bits : {8, 16}) {
    const QuantisedScene q = quantise(p, {bits, 30});
    const int n = p.patch_count;
    double carried = 0, after = 0, abs_error = 0, zeroed = 0;
    int zeros = 0;
    for (int i = 0; i < n; ++i) {
      double column = 0, column_q = 0;
      for (int j = 0; j < n; ++j) {
        column += q.area[j] * p.F(j, i);
        column_q += q.area[j] * q.form_factor(j, i);
        if (q.form_factor(j, i) == 0) {
          ++zeros;
          zeroed += q.area[j] * p.F(j, i);
        }
      }
      carried += column;
      after += column_q;
      abs_error += std::abs(column_q - column);
    }
    EXPECT_NEAR(q.energy_error_fraction, (after - carried) / carried, 1e-12) << bits;
    EXPECT_NEAR(q.energy_error_abs_fraction, abs_error / carried, 1e-12) << bits;
    EXPECT_NEAR(q.zeroed_energy_fraction, zeroed / carried, 1e-12) << bits;
    EXPECT_EQ(q.zero_fraction, zeros / static_cast<double>(n * n)) << bits;
    EXPECT_GE(q.energy_error_abs_fraction, std::abs(q.energy_error_fraction));
    // A fifth of the pairs are hidden, and the diagonal: at least that many zeros.
    EXPECT_GT(q.zero_fraction, 0.15) << bits;
  }
  // Fewer bits: more entries lost to zero, and more energy with them.
  const QuantisedScene q8 = quantise(p, {8, 30}), q16 = quantise(p, {16, 30});
  EXPECT_GT(q8.zero_fraction, q16.zero_fraction);
  EXPECT_GT(q8.zeroed_energy_fraction, q16.zeroed_energy_fraction);
}

}  // namespace
}  // namespace radbake
