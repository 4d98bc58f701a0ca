// Samples control the error: averaged over seeds and configurations (one configuration's error at
// one seed is too noisy to be monotone), the error against exact values falls at every step
// 4 → 16 → 64, without occluders (the kernel quadrature) and with them (the visibility too).
#include <gtest/gtest.h>

#include <vector>

#include "ff_test_scenes.h"
#include "formfactor/exact/howell.h"
#include "occluded_squares_reference.h"
#include "raycast_test_support.h"

namespace radbake::formfactor {
namespace {

struct Config {
  FormFactorScene scene;
  double exact;
};

double mean_error(const std::vector<Config>& configs, int n) {
  double sum = 0.0;
  for (const Config& c : configs) sum += testing::over_seeds(c.scene, 0, 1, c.exact, n, 5).mean;
  return sum / static_cast<double>(configs.size());
}

TEST(RaycastConvergence, UnoccludedErrorFallsWithSamples) {
  std::vector<Config> configs;
  for (double gap : {0.5, 1.0, 2.0})
    configs.push_back({testing::parallel_squares(gap), exact::howell::parallel_opposed_rectangles(1, 1, gap)});
  configs.push_back({testing::perpendicular_squares(), exact::howell::perpendicular_rectangles_shared_edge(1, 1, 1)});
  const double e4 = mean_error(configs, 4), e16 = mean_error(configs, 16), e64 = mean_error(configs, 64);
  EXPECT_GT(e4, e16);
  EXPECT_GT(e16, e64);
  // 1/N would divide the error by 4 at each step; ask for at least 2.5.
  EXPECT_GT(e4 / e16, 2.5);
  EXPECT_GT(e16 / e64, 2.5);
}

TEST(RaycastConvergence, OccludedErrorFallsWithSamples) {
  // Parallel squares at gap 1 with square occluders (centred, shifted, smaller and lower), against
  // the quadrature of the exact shadowed kernel. Measured mean errors over seeds 1 … 10 fall from
  // 15–31 % at 4 samples to 6.5–8.5 % at 16 and 0.7–1.4 % at 64.
  std::vector<Config> configs;
  for (const testing::SquareOccluder o :
       {testing::SquareOccluder{0.25, 0.25, 0.5, 0.5}, {0.35, 0.25, 0.5, 0.5}, {0.3, 0.3, 0.4, 0.3}}) {
    FormFactorScene s = testing::parallel_squares(1.0);
    s.occluders.push_back(testing::square_occluder(o.x, o.y, o.side, o.height));
    configs.push_back({s, testing::occluded_squares_factor(1.0, o)});
  }
  const double e4 = mean_error(configs, 4), e16 = mean_error(configs, 16), e64 = mean_error(configs, 64);
  EXPECT_GT(e4, e16);
  EXPECT_GT(e16, e64);
  EXPECT_LT(e64, 0.03);
}

}  // namespace
}  // namespace radbake::formfactor
