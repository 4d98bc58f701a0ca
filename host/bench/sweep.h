// What `radbake bench` measures: one knob at a time moved away from the normal preset, plus the three
// presets themselves, each point a `radbake bake` command line; and the reference every point is
// compared with. The quick sweep is the same shape on coarse patches, to keep the command working in CI.
#pragma once

#include <string>
#include <vector>

#include "formfactor/method.h"

namespace radbake::bench {

struct SweepPoint {
  std::string name;    // unique, used as the point's folder name: letters, digits, '-', '.'
  std::string knob;    // which knob this point moves: "preset", "method", "patch size", "bits", ...
  std::string value;   // the knob's value here, as the table shows it
  std::string preset;  // "draft", "normal" or "high" when the point is that preset, else empty
  // Arguments of `radbake bake` after SCENE (no --out, --quiet or cache options: the bench adds them).
  std::vector<std::string> bake_args;
  // Solve in double precision on the host (reference/) instead of on the target: the bake's mesh
  // and form factors at normal settings, the target's rule (Southwell) at its tolerance.
  bool double_solver = false;
  // Patch size as a share of the scene's mesh scale (Scene::mesh_scale; the bench turns it into
  // --patch-size, since the scale is the scene's); 0: the preset's.
  double patches_per_scale = 0;
  // A QEMU board ("m3") the point bakes on (--target qemu:BOARD): the bench skips the point, saying
  // why, when the board's image is not built or the bake on it fails, since the sweep's other
  // points do not need it.
  std::string qemu_board;
  // The target may refuse the point's mesh (resident on a scene whose coarse mesh is still more
  // than the arena holds): the bench skips it, saying why, rather than stopping the sweep.
  bool may_not_fit = false;
};

struct ReferenceSpec {
  double patches_per_scale = 32;  // finer than any point
  FormFactorMethod form_factors;
  double tolerance = 1e-12;  // relative residual of the Gauss–Seidel solve
};

struct Sweep {
  ReferenceSpec reference;
  std::vector<SweepPoint> points;
};

// The default sweep (a few minutes on two cores for the Cornell box) or the quick one (seconds).
// The reference uses the most accurate form-factor method there is ("high" when it is among
// form_factor_method_names(), else raycast with many samples).
Sweep make_sweep(bool quick);

}  // namespace radbake::bench
