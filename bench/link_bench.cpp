// Link figures, never asserted in tests:
//  - bytes on the wire for one solve on the emulator, resident and streaming, dense COLUMN runs
//    against zero runs, on the Cornell box with its blocks, beside what a dense float32 matrix of
//    the same scene would take (n² · 4 bytes, before any framing);
//  - throughput of the emulator's links: a resident upload's bytes over its wall time.
#include <benchmark/benchmark.h>

#include <map>
#include <memory>

#include "bench_scenes.h"
#include "link_fixture.h"
#include "target/remote_solve.h"

namespace radbake::bench {
namespace {

// Ray cast once per patch size, whatever the number of benchmarks that use it.
const RadiosityProblem& cornell_box(int patch_size) {
  static std::map<int, RadiosityProblem> computed;
  auto it = computed.find(patch_size);
  if (it == computed.end()) it = computed.emplace(patch_size, cornell_box_problem(patch_size)).first;
  return it->second;
}

// arg 0: patch size in mm (100: 292 patches, resident fits the 264k board; 70: 534, streaming
// only); arg 1: 0 resident, 1 streaming; arg 2: form-factor bits; arg 3: 0 dense COLUMN runs,
// 1 zero runs where smaller.
void BM_BytesPerSolve(benchmark::State& state) {
  const QuantisedScene q = quantise(cornell_box(static_cast<int>(state.range(0))), {static_cast<int>(state.range(2)), 30});
  const int n = q.patch_count;
  const TargetMode mode = state.range(1) == 0 ? TargetMode::resident : TargetMode::streaming;
  RemoteSolveOptions options;
  options.tolerance = 1e-3;
  options.column_encoding = state.range(3) == 0 ? ColumnEncoding::dense : ColumnEncoding::smallest;
  LinkStats stats;
  std::uint32_t shots = 0;
  for (auto _ : state) {
    EmulatorTransport emulator({"--profile", "264k"});
    TargetLink link(emulator);
    link.handshake();
    shots = solve_on_target(link, q, mode, options).report.shots;
    stats = link.stats();
  }
  const double dense = 4.0 * n * n;
  state.SetLabel(std::to_string(n) + " patches, " + (state.range(3) == 0 ? "dense" : "zero runs"));
  state.counters["bytes_sent"] = static_cast<double>(stats.bytes_sent);
  state.counters["column_bytes"] = static_cast<double>(stats.bytes_by_request[protocol::MessageType::column]);
  state.counters["bytes_received"] = static_cast<double>(stats.bytes_received);
  state.counters["dense_float32_bytes"] = dense;
  state.counters["sent_over_dense"] = static_cast<double>(stats.bytes_sent) / dense;
  state.counters["zero_fraction"] = q.zero_fraction;
  state.counters["shots"] = shots;
  state.counters["frames"] = static_cast<double>(stats.frames_sent);
}
BENCHMARK(BM_BytesPerSolve)
    ->ArgsProduct({{100}, {0, 1}, {16, 8}, {0, 1}})
    ->ArgsProduct({{70}, {1}, {16, 8}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

// arg 0: link (see link_fixture.h). Uploads a resident 256-patch RGB scene: about 140 KB.
void BM_LinkThroughput(benchmark::State& state) {
  const auto link_kind = static_cast<EmulatorLink>(state.range(0));
  const QuantisedScene q = quantise(closed_scene(256, 0.5, 3));
  std::uint64_t bytes = 0;
  for (auto _ : state) {
    state.PauseTiming();
    auto target = std::make_unique<ConnectedEmulator>(link_kind, std::vector<std::string>{"--profile", "264k"});
    auto link = std::make_unique<TargetLink>(target->transport());
    link->handshake();
    const std::uint64_t before = link->stats().bytes_sent + link->stats().bytes_received;
    state.ResumeTiming();
    RemoteScene remote(*link, q, TargetMode::resident);
    state.PauseTiming();
    bytes += link->stats().bytes_sent + link->stats().bytes_received - before;
    link.reset();
    target.reset();  // shutting the emulator down is not the link's time
    state.ResumeTiming();
  }
  state.SetLabel(emulator_link_name(link_kind));
  state.SetBytesProcessed(static_cast<std::int64_t>(bytes));
}
BENCHMARK(BM_LinkThroughput)->DenseRange(0, kEmulatorLinkCount - 1)->Unit(benchmark::kMillisecond)->MinTime(1.0)->UseRealTime();

}  // namespace
}  // namespace radbake::bench

namespace radbake::bench {
namespace {

// Wall time of a streaming solve on the 16k emulator over pipes; arg 0: lookahead (0 or 1).
void BM_StreamingSolve(benchmark::State& state) {
  const bool lookahead = state.range(0) != 0;
  const QuantisedScene q = quantise(closed_scene(256, 0.5, 1));
  std::uint32_t shots = 0;
  std::uint64_t frames = 0;
  for (auto _ : state) {
    state.PauseTiming();
    EmulatorTransport emulator({"--profile", "16k"});
    TargetLink link(emulator);
    link.handshake();
    RemoteScene remote(link, q, TargetMode::streaming);
    RemoteSolveOptions options;
    options.tolerance = 1e-3;
    options.lookahead = lookahead;
    state.ResumeTiming();
    shots = remote.solve(options).report.shots;
    frames = link.stats().frames_sent;
  }
  state.SetLabel(lookahead ? "lookahead" : "plain");
  state.counters["shots"] = shots;
  state.counters["frames_sent"] = static_cast<double>(frames);
}
BENCHMARK(BM_StreamingSolve)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->MinTime(1.0);

}  // namespace
}  // namespace radbake::bench
