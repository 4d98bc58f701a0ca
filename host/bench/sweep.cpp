#include "bench/sweep.h"

#include <algorithm>
#include <utility>

namespace radbake::bench {

namespace {

FormFactorMethod most_accurate_method(int samples) {
  const std::vector<std::string>& names = form_factor_method_names();
  FormFactorMethod m;
  m.name = std::find(names.begin(), names.end(), "high") != names.end() ? "high" : "raycast";
  m.samples = samples;
  return m;
}

SweepPoint point(std::string name, std::string knob, std::string value, std::vector<std::string> bake_args) {
  SweepPoint p;
  p.name = std::move(name);
  p.knob = std::move(knob);
  p.value = std::move(value);
  p.bake_args = std::move(bake_args);
  return p;
}

SweepPoint preset_point(const std::string& preset) {
  SweepPoint p = point(preset, "preset", preset, {"--quality", preset});
  p.preset = preset;
  return p;
}

SweepPoint double_solver_point() {
  SweepPoint p = point("solver-double", "solver", "double (host)", {"--quality", "normal"});
  p.double_solver = true;
  return p;
}

SweepPoint knob_point(const std::string& knob, const std::string& flag, const std::string& value,
                      std::vector<std::string> extra = {}) {
  std::string name = knob + "-" + value;
  std::replace(name.begin(), name.end(), ' ', '-');
  std::vector<std::string> args{"--quality", "normal", flag, value};
  args.insert(args.end(), extra.begin(), extra.end());
  return point(name, knob, value, args);
}

}  // namespace

Sweep make_sweep(bool quick) {
  Sweep s;
  if (quick) {
    // Coarse everywhere: the box has tens of patches, every point takes well under a second.
    s.reference.patches_per_scale = 8;
    s.reference.form_factors = most_accurate_method(4);
    s.points = {preset_point("normal"), knob_point("bits", "--ff-bits", "8"), knob_point("mode", "--mode", "streaming"),
                double_solver_point()};
    for (SweepPoint& p : s.points) p.patches_per_scale = 4;
    return s;
  }
  // Finer than any point (scale/24 against high's /20 and normal's /16) with the accurate kernel at
  // as many samples as any point uses; finer still (/32) took more than the few minutes the whole
  // sweep may take on two cores (its form factors alone are 80-150 s of the default sweep).
  s.reference.patches_per_scale = 24;
  s.reference.form_factors = most_accurate_method(16);
  s.points = {preset_point("draft"), preset_point("normal"), preset_point("high")};
  // Ray casting at 4 samples only: 16 cost four times as much for the same view (0.0233 against
  // 0.0244) in the first full sweep, and 64 (4,096 rays a pair) take minutes.
  s.points.push_back(knob_point("raycast samples", "--ff-samples", "4", {"--ff-method", "raycast"}));
  for (const char* res : {"32", "128"})
    s.points.push_back(knob_point("hemicube resolution", "--ff-resolution", res, {"--ff-method", "hemicube"}));
  // The high method's samples above normal's 4 (what the presets chose 4 over).
  s.points.push_back(knob_point("high samples", "--ff-samples", "16", {"--ff-method", "high"}));
  for (const double per_scale : {8.0, 20.0}) {
    const std::string n = std::to_string(static_cast<int>(per_scale));
    SweepPoint p = point("patch-size-" + n, "patch size", "scale/" + n, {"--quality", "normal"});
    p.patches_per_scale = per_scale;
    s.points.push_back(p);
  }
  // The row beside each standing contact (scene::MeshOptions::contact_grading, default 0.25): none,
  // half and twice as wide; chosen on the furnished rooms (docs/bench/furnished-rooms.md).
  for (const char* grading : {"0", "0.125", "0.5"})
    s.points.push_back(knob_point("contact grading", "--contact-grading", grading));
  for (const char* bits : {"8", "12"}) s.points.push_back(knob_point("bits", "--ff-bits", bits));
  for (const char* tol : {"1e-2", "1e-3", "1e-5"}) s.points.push_back(knob_point("tolerance", "--tolerance", tol));
  // Resident against streaming on a mesh that fits the emulator resident (240 KiB arena: scale/4,
  // 184 patches on the Cornell box, 289 on the long room; normal's mesh needs megabytes), so
  // the pair differs in the mode alone. The dining room's 364 RGB patches there are more than the
  // arena holds resident (340): its resident point is skipped, saying so.
  for (const char* mode : {"resident", "streaming"}) {
    SweepPoint p = knob_point("mode", "--mode", mode);
    p.value += ", scale/4";
    p.patches_per_scale = 4;
    p.may_not_fit = std::string(mode) == "resident";
    s.points.push_back(p);
  }
  s.points.push_back(double_solver_point());
  // The two-level solve (--elements K, bake/element_stage.h): coarse patches shoot, K × K elements
  // each receive by a final gather; scale/8 with 2 × 2 has normal's element count.
  for (const auto& [per_scale, k] : {std::pair{8, 2}, std::pair{8, 3}, std::pair{6, 3}}) {
    const std::string n = std::to_string(per_scale), kk = std::to_string(k);
    SweepPoint p = point("elements-" + kk + "-extent-" + n, "elements", kk + " x " + kk + ", scale/" + n,
                         {"--quality", "normal", "--elements", kk});
    p.patches_per_scale = per_scale;
    s.points.push_back(p);
  }
  // The solve on a Cortex-M3 under QEMU, its instructions counted: scale/4 (184 patches on the
  // Cornell box) is resident in the M3's 56 KiB arena and takes about 8 s at QEMU's UART speed.
  SweepPoint m3 = point("target-qemu-m3", "target", "qemu:m3, scale/4",
                        {"--quality", "normal", "--target", "qemu:m3", "--count-instructions"});
  m3.patches_per_scale = 4;
  m3.qemu_board = "m3";
  s.points.push_back(m3);
  return s;
}

}  // namespace radbake::bench
