// The stage rule's payoff, measured: a full bake, a material-only re-bake (form factors from the
// cache, solve and display again) and a view-only re-bake (display only) of the shipped Cornell box
// on the emulator. Compare the three medians of one run.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

#include "bake/baker.h"

namespace radbake::bench {
namespace {

const std::filesystem::path kScenes = std::filesystem::path(__FILE__).parent_path().parent_path() / "scenes";

// A scratch folder with a copy of the Cornell box whose red wall can be repainted.
struct BakeScratch {
  std::filesystem::path dir = std::filesystem::temp_directory_path() / ("radbake-bake-bench-" + std::to_string(::getpid()));
  std::string mtl;
  BakeScratch() {
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    std::filesystem::copy_file(kScenes / "cornell-box.obj", dir / "cornell-box.obj");
    std::ifstream in(kScenes / "cornell-box.mtl");
    std::stringstream s;
    s << in.rdbuf();
    mtl = s.str();
    paint_red("0.63 0.065 0.05");
  }
  ~BakeScratch() { std::filesystem::remove_all(dir); }
  void paint_red(const std::string& kd) const {
    std::string m = mtl;
    m.replace(m.find("Kd 0.63 0.065 0.05"), 18, "Kd " + kd);
    std::ofstream(dir / "cornell-box.mtl") << m;
  }
  bake::BakeOptions options(double patch_size) const {
    bake::BakeOptions o;
    o.scene = dir / "cornell-box.obj";
    o.out = dir / "out";
    o.cache_dir = dir / "cache";
    o.patch_size = patch_size;
    return o;
  }
};

void report_stages(benchmark::State& state, const bake::BakeReport& report) {
  state.counters["patches"] = static_cast<double>(report.scene.patches);
  for (const bake::StageEntry& s : report.stages.entries)
    if (s.ran) state.counters[s.stage + "_s"] = s.seconds;
}

void BM_BakeFull(benchmark::State& state) {
  const BakeScratch scratch;
  bake::BakeOptions o = scratch.options(static_cast<double>(state.range(0)));
  o.use_cache = false;
  bake::BakeReport last;
  for (auto _ : state) {
    std::filesystem::remove_all(o.out);  // no earlier bake to reuse
    last = bake::Baker().bake(o).report;
  }
  report_stages(state, last);
}

void BM_BakeMaterialChange(benchmark::State& state) {
  const BakeScratch scratch;
  const bake::BakeOptions o = scratch.options(static_cast<double>(state.range(0)));
  bake::Baker().bake(o);
  bake::BakeReport last;
  bool dark = false;
  for (auto _ : state) {
    state.PauseTiming();
    scratch.paint_red((dark = !dark) ? "0.2 0.065 0.05" : "0.63 0.065 0.05");
    state.ResumeTiming();
    last = bake::Baker().bake(o).report;
  }
  report_stages(state, last);
}

void BM_BakeViewChange(benchmark::State& state) {
  const BakeScratch scratch;
  bake::BakeOptions o = scratch.options(static_cast<double>(state.range(0)));
  bake::Baker().bake(o);
  bake::BakeReport last;
  bool left = false;
  for (auto _ : state) {
    o.camera = (left = !left) ? "100,274,-800,278,274,280,0,1,0,40" : "450,274,-800,278,274,280,0,1,0,40";
    last = bake::Baker().bake(o).report;
  }
  report_stages(state, last);
}

// 70 mm patches: 534 patches, a bake of a few seconds.
BENCHMARK(BM_BakeFull)->Arg(70)->Unit(benchmark::kMillisecond)->Iterations(3)->Repetitions(3)->ReportAggregatesOnly(true);
BENCHMARK(BM_BakeMaterialChange)
    ->Arg(70)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_BakeViewChange)->Arg(70)->Unit(benchmark::kMillisecond)->Iterations(3)->Repetitions(3)->ReportAggregatesOnly(true);

}  // namespace
}  // namespace radbake::bench
