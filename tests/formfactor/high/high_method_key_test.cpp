// high through the one dispatch (formfactor/method.h): its name, its numbers and its cache key,
// which changes with every parameter that changes the numbers and never with the thread count.
#include <gtest/gtest.h>

#include <set>

#include "ff_test_scenes.h"
#include "formfactor/high/high.h"
#include "formfactor/method.h"

namespace radbake {
namespace {

TEST(HighMethod, IsDispatchedByName) {
  const auto& names = form_factor_method_names();
  EXPECT_NE(std::find(names.begin(), names.end(), "high"), names.end());
  FormFactorScene s = formfactor::testing::parallel_squares(1.0);
  s.occluders.push_back(formfactor::testing::square_occluder(0.25, 0.25, 0.5, 0.5));
  FormFactorMethod m;
  m.name = "high";
  m.samples = 4;
  m.seed = 9;
  m.visibility = "rays";
  FormFactorRunStats stats;
  const FormFactorMatrix f = compute_form_factors(s, m, {}, &stats);
  formfactor::HighOptions o;
  o.visibility = formfactor::HighVisibility::rays;
  o.samples_per_pair = 4;
  o.seed = 9;
  EXPECT_TRUE(f.values == formfactor::high_form_factors(s, o).values);
  EXPECT_EQ(stats.pairs, 1u);
  EXPECT_EQ(stats.pairs_traced, 1u);
  EXPECT_EQ(stats.rays, 16u);
}

TEST(HighMethod, CacheKeysDifferByEveryParameterButThreads) {
  FormFactorMethod base;
  base.name = "high";
  std::set<std::string> keys;
  auto key = [](FormFactorMethod m) { return form_factor_method_key(m); };
  FormFactorMethod m = base;
  keys.insert(key(m));
  m.samples = 64;
  keys.insert(key(m));
  m = base;
  m.seed = 2;  // the rays' seed
  keys.insert(key(m));
  m = base;
  m.quadrature_order = 12;
  keys.insert(key(m));
  m = base;
  m.visibility = "clip";
  keys.insert(key(m));
  m = base;
  m.name = "raycast";
  keys.insert(key(m));
  m = base;
  m.name = "exact-unoccluded";
  keys.insert(key(m));
  EXPECT_EQ(keys.size(), 7u);
  m = base;
  m.threads = 1;
  EXPECT_EQ(key(m), key(base));
  m = base;
  m.resolution = 64;  // a hemicube knob: not high's
  EXPECT_EQ(key(m), key(base));
  // rays keeps the key it had before clip existed, so its cached matrices stay valid.
  EXPECT_EQ(key(base), "high samples=16 seed=1 order=8");
  FormFactorMethod clip = base;
  clip.visibility = "clip";
  EXPECT_EQ(key(clip), "high visibility=clip samples=16 order=8");
  m = clip;
  m.seed = 2;  // clip draws no random numbers
  EXPECT_EQ(key(m), key(clip));
}

}  // namespace
}  // namespace radbake
