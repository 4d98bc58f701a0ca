// Linear radiosity → 8-bit sRGB, one channel at a time.
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "image/image.h"

namespace radbake::image {

namespace {

const char* curve_name(ToneCurve curve) {
  switch (curve) {
    case ToneCurve::clamp: return "clamp";
    case ToneCurve::reinhard: return "reinhard";
  }
  return "unknown";
}

}  // namespace

std::string to_string(const ToneMap& t) {
  std::ostringstream text;
  text << "exposure " << t.exposure << ", " << curve_name(t.curve);
  return text.str();
}

double apply_tone_curve(double exposed, ToneCurve curve) {
  if (std::isnan(exposed)) throw std::invalid_argument("tone curve: NaN value");
  if (exposed <= 0.0) return 0.0;
  switch (curve) {
    case ToneCurve::clamp: return exposed < 1.0 ? exposed : 1.0;
    // x / (1 + x) tends to 1 but overflows to NaN at infinity: infinity is white.
    case ToneCurve::reinhard: return std::isinf(exposed) ? 1.0 : exposed / (1.0 + exposed);
  }
  throw std::invalid_argument("tone curve: unknown curve");
}

double srgb_encode(double linear) {
  // IEC 61966-2-1: the linear segment below 0.0031308 avoids an infinite slope at black.
  if (linear <= 0.0031308) return 12.92 * linear;
  return 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
}

std::uint8_t display_byte(double linear, const ToneMap& tone) {
  if (!std::isfinite(tone.exposure) || tone.exposure <= 0.0)
    throw std::invalid_argument("tone map: exposure must be finite and > 0, not " + std::to_string(tone.exposure));
  const double encoded = srgb_encode(apply_tone_curve(linear * tone.exposure, tone.curve));
  return static_cast<std::uint8_t>(std::lround(encoded * 255.0));
}

}  // namespace radbake::image
