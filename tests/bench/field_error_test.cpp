#include "bench/field_error.h"

#include <cmath>

#include <gtest/gtest.h>

namespace radbake::bench {
namespace {

// Two surfaces: surface 0 has two unit patches at x = 0 and x = 1, surface 1 one patch of area 2.
PatchField reference_field() {
  return {{0, 1, {0, 0, 0}, {1, 1, 1}}, {0, 1, {1, 0, 0}, {2, 2, 2}}, {1, 2, {0, 5, 0}, {4, 4, 4}}};
}

TEST(FieldError, IdenticalFieldsHaveNoError) {
  const FieldError e = field_error(reference_field(), reference_field());
  EXPECT_EQ(e.surface_rms, 0);
  EXPECT_EQ(e.surface_max, 0);
  EXPECT_EQ(e.patch_rms, 0);
  EXPECT_EQ(e.patch_max, 0);
}

TEST(FieldError, AUniformScaleIsThatRelativeErrorEverywhere) {
  PatchField f = reference_field();
  for (PatchSample& p : f) p.radiosity *= 1.03;
  const FieldError e = field_error(f, reference_field());
  EXPECT_NEAR(e.surface_rms, 0.03, 1e-12);
  EXPECT_NEAR(e.surface_max, 0.03, 1e-12);
  EXPECT_NEAR(e.patch_rms, 0.03, 1e-12);
  EXPECT_NEAR(e.patch_max, 0.03, 1e-12);
}

TEST(FieldError, OnePerturbedPatchGivesTheAreaWeightedRms) {
  PatchField f = reference_field();
  f[1].radiosity = {2.2, 2.2, 2.2};  // +10 % on one unit patch of surface 0
  const FieldError e = field_error(f, reference_field());
  // Patches: relative errors 0, 0.1, 0 with areas 1, 1, 2 → sqrt(0.01 · 1 / 4).
  EXPECT_NEAR(e.patch_rms, std::sqrt(0.01 / 4), 1e-12);
  EXPECT_NEAR(e.patch_max, 0.1, 1e-12);
  // Surface 0's mean goes from 1.5 to 1.6: 1/15; surface 1 exact; RMS over the two surfaces.
  EXPECT_NEAR(e.surface_max, 0.1 / 1.5, 1e-12);
  EXPECT_NEAR(e.surface_rms, std::sqrt((0.1 / 1.5) * (0.1 / 1.5) / 2), 1e-12);
}

TEST(FieldError, ACoarseFieldIsResampledByTheNearestCentroidOnTheSameSurface) {
  // One patch per surface, at the centre of surface 0's two reference patches' span, nearer x = 1.
  const PatchField coarse{{0, 2, {0.8, 0, 0}, {2, 2, 2}}, {1, 2, {0, 5, 0}, {4, 4, 4}}};
  const FieldError e = field_error(coarse, reference_field());
  // Both surface-0 reference patches take 2: errors 1 (on value 1) and 0, areas 1, 1, 2.
  EXPECT_NEAR(e.patch_rms, std::sqrt(1.0 / 4), 1e-12);
  EXPECT_NEAR(e.patch_max, 1.0, 1e-12);
  // Surface 0's mean 2 against 1.5.
  EXPECT_NEAR(e.surface_max, 0.5 / 1.5, 1e-12);
}

TEST(FieldError, ADarkReferencePatchIsJudgedAtATenthOfItsSurfacesMean) {
  PatchField ref = reference_field();
  ref[0].radiosity = {0, 0, 0};  // surface 0's mean is now 1: a dark patch is judged against 0.1
  PatchField f = ref;
  f[0].radiosity = {0.05, 0.05, 0.05};
  EXPECT_NEAR(field_error(f, ref).patch_max, 0.5, 1e-12);
  // A surface whose mean is zero falls back to 1e-6 of the largest reference value (4).
  ref[2].radiosity = {0, 0, 0};
  f = ref;
  f[2].radiosity = {2e-6, 2e-6, 2e-6};
  EXPECT_NEAR(field_error(f, ref).surface_max, 1.0, 1e-9);
}

TEST(FieldError, NamesASurfaceTheFieldLacks) {
  const PatchField only_surface_0{{0, 2, {0.5, 0, 0}, {1, 1, 1}}};
  try {
    field_error(only_surface_0, reference_field());
    FAIL() << "expected a refusal";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("surface 1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(field_error(reference_field(), {}), std::invalid_argument);
}

}  // namespace
}  // namespace radbake::bench
