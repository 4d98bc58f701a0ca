#include "bench/sweep.h"

#include <algorithm>

namespace radbake::bench {

namespace {

FormFactorMethod most_accurate_method(int samples) {
  const std::vector<std::string>& names = form_factor_method_names();
  FormFactorMethod m;
  m.name = std::find(names.begin(), names.end(), "high") != names.end() ? "high" : "raycast";
  m.samples = samples;
  return m;
}

SweepPoint preset_point(const std::string& preset) {
  return {preset, "preset", preset, preset, {"--quality", preset}, false};
}

SweepPoint knob_point(const std::string& knob, const std::string& flag, const std::string& value,
                      std::vector<std::string> extra = {}) {
  std::string name = knob + "-" + value;
  std::replace(name.begin(), name.end(), ' ', '-');
  std::vector<std::string> args{"--quality", "normal", flag, value};
  args.insert(args.end(), extra.begin(), extra.end());
  return {name, knob, value, "", args, false};
}

}  // namespace

Sweep make_sweep(bool quick) {
  Sweep s;
  if (quick) {
    // Coarse everywhere: the box has tens of patches, every point takes well under a second.
    s.reference.patches_per_extent = 8;
    s.reference.form_factors = most_accurate_method(4);
    s.points = {preset_point("normal"),
                knob_point("bits", "--ff-bits", "8"),
                knob_point("mode", "--mode", "streaming"),
                {"solver-double", "solver", "double (host)", "", {"--quality", "normal"}, true}};
    for (SweepPoint& p : s.points) p.patches_per_extent = 4;
    return s;
  }
  // Finer than any point (extent/24 against high's /20 and normal's /16) with the accurate kernel;
  // finer still (/32) took more than the few minutes the whole sweep may take on two cores.
  s.reference.patches_per_extent = 24;
  s.reference.form_factors = most_accurate_method(16);
  s.points = {preset_point("draft"), preset_point("normal"), preset_point("high")};
  // 64 samples is 4,096 rays a pair: minutes at normal's 1,936 patches, past the sweep's budget.
  for (const char* samples : {"4", "16"})
    s.points.push_back(knob_point("raycast samples", "--ff-samples", samples, {"--ff-method", "raycast"}));
  for (const char* res : {"32", "128"})
    s.points.push_back(knob_point("hemicube resolution", "--ff-resolution", res, {"--ff-method", "hemicube"}));
  s.points.push_back(knob_point("high samples", "--ff-samples", "4", {"--ff-method", "high"}));
  for (const double per_extent : {8.0, 20.0}) {
    const std::string n = std::to_string(static_cast<int>(per_extent));
    SweepPoint p{"patch-size-" + n, "patch size", "extent/" + n, "", {"--quality", "normal"}};
    p.patches_per_extent = per_extent;
    s.points.push_back(p);
  }
  for (const char* bits : {"8", "12"}) s.points.push_back(knob_point("bits", "--ff-bits", bits));
  for (const char* tol : {"1e-2", "1e-3", "1e-5"}) s.points.push_back(knob_point("tolerance", "--tolerance", tol));
  for (const char* mode : {"resident", "streaming"}) s.points.push_back(knob_point("mode", "--mode", mode));
  s.points.push_back({"solver-double", "solver", "double (host)", "", {"--quality", "normal"}, true});
  return s;
}

}  // namespace radbake::bench
