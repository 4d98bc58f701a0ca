#include "bake/quality.h"

#include <stdexcept>

namespace radbake::bake {

Quality parse_quality(std::string_view text) {
  if (text == "draft") return Quality::draft;
  if (text == "normal") return Quality::normal;
  if (text == "high") return Quality::high;
  throw std::invalid_argument("unknown quality '" + std::string(text) + "' (draft, normal or high)");
}

const char* to_string(Quality quality) {
  switch (quality) {
    case Quality::draft: return "draft";
    case Quality::normal: return "normal";
    case Quality::high: return "high";
  }
  return "?";
}

BakeSettings preset(Quality quality) {
  BakeSettings s;
  switch (quality) {
    case Quality::draft:
      s.patches_per_extent = 8;
      s.form_factors.name = "high";
      s.form_factors.samples = 4;
      s.form_factor_bits = 12;
      s.tolerance = 1e-3;
      break;
    case Quality::normal:
      s.patches_per_extent = 16;
      s.form_factors.name = "high";
      s.form_factors.samples = 16;
      s.form_factor_bits = 16;
      s.tolerance = 1e-4;
      break;
    case Quality::high:
      s.patches_per_extent = 20;
      s.form_factors.name = "high";
      s.form_factors.samples = 16;
      s.form_factor_bits = 16;
      s.tolerance = 1e-5;
      break;
  }
  return s;
}

}  // namespace radbake::bake
