// How far a point's view is from the reference's view of the same camera, as one number a user can
// read off a picture: linear luminance compared pixel by pixel over the pixels that show lit surface.
//
// Why linear and not view.png: each bake picks its own exposure (bake_exposure in display_stage.cpp),
// so two PNGs of the same radiosity at different exposures differ everywhere; the PNG also clips
// the lights, quantises to 8 bits and bends values through the sRGB curve. view.exr holds the
// rendered radiosity before any of that, so the comparison is of the solutions, not of the tone map
// (and so the exposure each picture was shown at does not matter).
//
// Over the compared pixels P (reference_view.h decides which), with L the Rec. 709 luminance,
// L̄ the reference's mean over P:
//   rms = sqrt(mean over P of (L − L_ref)²) / L̄   — the typical error, relative to the picture's level;
//   p99 = the 99th percentile (nearest rank) over P of |L − L_ref| / max(L_ref, kDarkFraction · L̄)
//         — the error of the worst one percent of pixels, each relative to its own level, with
//         shadows judged against a tenth of the mean as field_error.h does.
// A uniform image scaled by 1.1 gives 0.1 in both.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "image/image.h"

namespace radbake::bench {

struct ViewDifference {
  double rms = 0;
  double p99 = 0;
  std::size_t pixels = 0;  // how many were compared
};

// One entry per pixel, row-major like LinearImage: non-zero where the pixel is compared.
using PixelMask = std::vector<std::uint8_t>;

double luminance(glm::vec3 rgb);  // Rec. 709, as image::auto_exposure

// Throws std::invalid_argument when the images' sizes differ, the mask's size is not theirs, or
// the mask selects no pixel the reference shows lit (mean luminance not positive).
ViewDifference view_difference(const image::LinearImage& view, const image::LinearImage& reference, const PixelMask& compared);

// The signed difference (L − L_ref) / L̄ as a picture: white where equal, towards red where the
// point is brighter, towards blue where darker, full colour at ±kDifferencePictureRange; pixels not
// compared are black. Linear values, to be written with exposure 1 and the clamp curve.
inline constexpr double kDifferencePictureRange = 0.25;
image::LinearImage difference_picture(const image::LinearImage& view, const image::LinearImage& reference,
                                      const PixelMask& compared);

}  // namespace radbake::bench
