// How far a solved field is from the reference field, in the two ways the bench reports:
//   per surface: the area-weighted mean radiosity of each surface and channel, compared with the
//     reference's mean of the same surface (what a user sees as "this wall is too dark");
//   per patch: each reference patch takes the value of the field's patch on the same surface whose
//     centroid is nearest (the field is resampled onto the reference mesh, which is finer), and is
//     compared with the reference's own value (what shows as blotches and missing shadows).
// Each comparison is a relative error |value − reference| / reference per channel. The RMS over
// surfaces counts every surface and channel once; the RMS over patches weights each reference patch
// by its area (fine and coarse regions of a mesh count for what they cover).
// A reference patch darker than kDarkFraction of its surface's mean (in shadow, or where no light
// reaches, such as under a box) is judged against that level instead of its own near-zero value: a
// shadow edge a coarse mesh puts one patch off is an error of the order of the surface's light, not
// a millionfold one. Means below kNegligibleFraction of the largest reference value use that floor.
#pragma once

#include "bench/patch_field.h"

namespace radbake::bench {

inline constexpr double kDarkFraction = 0.1;
inline constexpr double kNegligibleFraction = 1e-6;

struct FieldError {
  double surface_rms = 0;
  double surface_max = 0;
  double patch_rms = 0;
  double patch_max = 0;
};

// Throws std::invalid_argument when the reference is empty, or names a surface the field has no
// patch on (the two fields do not come from the same scene).
FieldError field_error(const PatchField& field, const PatchField& reference);

}  // namespace radbake::bench
