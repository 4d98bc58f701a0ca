// Google Benchmark figures for the solvers (never asserted in tests):
//  - fixed-point core: time per receiver-channel update (items/s), RGB and grey;
//  - reference solvers: row operations (one row or column of F touched) to reach 1% and 0.1%
//    relative error (||B − B*||₂ / ||B*||₂ against the direct solve) on the closed scene.
// Instruction counts come from scripts/bench-instructions (callgrind), which are repeatable.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "bench_scenes.h"
#include "fixed/fixed_solve.h"
#include "reference/reference_solver.h"
#include "solver/southwell.h"

namespace radbake::bench {
namespace {

struct Resident {
  const QuantisedScene* scene;
  static bool fetch(void* self, std::uint16_t shooter, FormFactorColumn* column) {
    *column = static_cast<Resident*>(self)->scene->column(shooter);
    return true;
  }
};

void start(fw::Solver& solver, std::vector<std::uint32_t>& arena, const QuantisedScene& q) {
  const std::size_t channels = q.channel_count;
  fw::solver_init(solver, reinterpret_cast<std::uint8_t*>(arena.data()), arena.size() * 4, q.patch_count, q.channel_count);
  for (std::uint16_t i = 0; i < q.patch_count; ++i)
    fw::solver_set_patch(solver, i, q.area[i], &q.reflectance[i * channels], &q.emission[i * channels]);
  fw::solver_start(solver);
}

// Shots of the fixed-point core; arg 0 = patches, arg 1 = channels.
void BM_FixedPointShot(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const int channels = static_cast<int>(state.range(1));
  const QuantisedScene q = quantise(closed_scene(n, 0.9, channels));
  std::vector<std::uint32_t> arena(fw::solver_arena_bytes(q.patch_count, q.channel_count) / 4 + 1);
  fw::Solver solver;
  start(solver, arena, q);
  for (auto _ : state) {
    if (solver.report.unshot_power == 0) {
      state.PauseTiming();
      start(solver, arena, q);
      state.ResumeTiming();
    }
    benchmark::DoNotOptimize(fw::solver_shoot(solver, q.column(fw::solver_next_shooter(solver))));
  }
  state.SetItemsProcessed(state.iterations() * n * channels);
  state.counters["ns_per_update"] = benchmark::Counter(static_cast<double>(state.iterations() * n * channels),
                                                       benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_FixedPointShot)->Args({256, 1})->Args({256, 3})->Args({1024, 1})->Args({1024, 3})->Unit(benchmark::kMicrosecond);

double relative_error(std::span<const double> b, const std::vector<double>& exact) {
  double num = 0, den = 0;
  for (std::size_t k = 0; k < exact.size(); ++k) {
    num += (b[k] - exact[k]) * (b[k] - exact[k]);
    den += exact[k] * exact[k];
  }
  return std::sqrt(num / den);
}

// Row operations to 1% and 0.1%; arg 0 = solver index, arg 1 = ρ in percent.
void BM_ReferenceRowOps(benchmark::State& state) {
  const auto name = reference_solver_names()[static_cast<std::size_t>(state.range(0))];
  const double rho = static_cast<double>(state.range(1)) / 100.0;
  const RadiosityProblem p = closed_scene(256, rho, 1);
  const std::vector<double> exact = make_reference_solver("direct")->solve(p, {}).radiosity;
  const auto solver = make_reference_solver(name);
  std::int64_t to_1 = -1, to_01 = -1;
  for (auto _ : state) {
    to_1 = to_01 = -1;
    ReferenceOptions o;
    o.tolerance = 1e-12;
    o.max_row_ops = 10'000'000;
    o.observer = [&](std::int64_t row_ops, std::span<const double> b) {
      const double e = relative_error(b, exact);
      if (to_1 < 0 && e <= 1e-2) to_1 = row_ops;
      if (to_01 < 0 && e <= 1e-3) to_01 = row_ops;
    };
    benchmark::DoNotOptimize(solver->solve(p, o));
  }
  state.SetLabel(std::string(name) + " rho=" + std::to_string(rho).substr(0, 4));
  state.counters["row_ops_to_1pct"] = static_cast<double>(to_1);
  state.counters["row_ops_to_0.1pct"] = static_cast<double>(to_01);
  state.counters["sweeps_to_0.1pct"] = static_cast<double>(to_01) / 256.0;
}
BENCHMARK(BM_ReferenceRowOps)->ArgsProduct({{0, 1, 2}, {50, 90}})->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace radbake::bench

namespace radbake::bench {
namespace {

// What lookahead (choosing each shooter one shot early, for pipelined streaming) costs in shots
// to the same tolerance; arg 0: ρ in percent.
void BM_LookaheadShotCost(benchmark::State& state) {
  const double rho = static_cast<double>(state.range(0)) / 100.0;
  const QuantisedScene q = quantise(closed_scene(256, rho, 3));
  std::uint32_t plain = 0, ahead = 0;
  for (auto _ : state) {
    FixedSolveOptions o;
    o.tolerance = 1e-4;
    plain = solve_fixed(q, o).report.shots;
    o.lookahead = true;
    ahead = solve_fixed(q, o).report.shots;
  }
  state.counters["shots_plain"] = plain;
  state.counters["shots_lookahead"] = ahead;
  state.counters["extra_shots_pct"] = 100.0 * (static_cast<double>(ahead) / plain - 1.0);
}
BENCHMARK(BM_LookaheadShotCost)->Arg(50)->Arg(90)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace radbake::bench
