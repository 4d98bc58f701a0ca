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

// From `radbake bench scenes/cornell-box.obj` (docs/bench/cornell-box.md), view RMS error against
// the reference and time from scene to radiosity on two cores. All three use the high method: ray
// casting alone overestimates pairs that share an edge, and the hemicube at 128 pixels is twice as
// wrong (view 0.041) for a third of the time. Its samples (rays only where a blocker can intervene)
// are 4 everywhere: 16 cost 1.6 to 3.9 times the form-factor time (five sweeps) for 1 % of view
// error (0.0230 against 0.0232 at extent/16). The mesh is what buys accuracy: extent/8, /16 and
// /20 give 0.092, 0.023 and 0.011.
BakeSettings preset(Quality quality) {
  BakeSettings s;
  switch (quality) {
    case Quality::draft:
      // The fast end of the front: under a second, 9 % view error. 12 bits and 1e-3 send 30 % fewer
      // bytes than 16 and 1e-4 for 0.4 % more error (0.0923 against 0.0919): what counts on a slow link.
      s.patches_per_scale = 8;
      s.form_factors.name = "high";
      s.form_factors.samples = 4;
      s.form_factor_bits = 12;
      s.tolerance = 1e-3;
      break;
    case Quality::normal:
      // A quarter of draft's error for about ten times its time (4.5 s against 0.43 s). 1e-3 costs 1 % more error, 1e-2 a
      // quarter more (0.0292); 1e-5 and 12 or 16 bits are the same view (0.0232).
      s.patches_per_scale = 16;
      s.form_factors.name = "high";
      s.form_factors.samples = 4;
      s.form_factor_bits = 16;
      s.tolerance = 1e-4;
      break;
    case Quality::high:
      // Half normal's error for about three times its time; the finest mesh below the bench's
      // reference (scale/24), so the finest its figures can vouch for.
      s.patches_per_scale = 20;
      s.form_factors.name = "high";
      s.form_factors.samples = 4;
      s.form_factor_bits = 16;
      s.tolerance = 1e-5;
      break;
  }
  return s;
}

}  // namespace radbake::bake
