// A solve through a link that damages bytes (tests/support/byte_fault_transport.h): wall time and
// what the link did to get through, never asserted in tests. The Cornell box on the emulator's
// 264k profile (4096-byte payloads): at 100 mm (292 RGB patches) resident, at 70 mm (534)
// streaming, a column for every shot; the same seed each run.
#include <benchmark/benchmark.h>

#include <map>

#include "bench_scenes.h"
#include "link_fixture.h"
#include "support/byte_fault_transport.h"
#include "target/remote_solve.h"

namespace radbake::bench {
namespace {

const QuantisedScene& quantised_cornell_box(int patch_size) {
  static std::map<int, QuantisedScene> computed;
  auto it = computed.find(patch_size);
  if (it == computed.end()) it = computed.emplace(patch_size, quantise(cornell_box_problem(patch_size))).first;
  return it->second;
}

// arg 0: bytes damaged each way, per 10^5 (3: 0.03 %, 30: 0.3 %), split between flips, drops and
// duplicates; arg 1: patch size in mm (100: resident, 70: streaming).
void BM_NoisyLinkSolve(benchmark::State& state) {
  const QuantisedScene& q = quantised_cornell_box(static_cast<int>(state.range(1)));
  const TargetMode mode = state.range(1) >= 100 ? TargetMode::resident : TargetMode::streaming;
  const double rate = static_cast<double>(state.range(0)) * 1e-5;
  RemoteSolveOptions options;
  options.tolerance = 1e-3;
  LinkStats stats;
  std::string failure;
  for (auto _ : state) {
    EmulatorTransport emulator({"--profile", "264k"});
    testing::ByteFaultTransport noisy(emulator, testing::each_fault(rate), 42);
    TargetLink link(noisy);
    try {
      link.handshake();
      solve_on_target(link, q, mode, options);
    } catch (const std::exception& e) {
      failure = e.what();
    }
    stats = link.stats();
  }
  state.counters["timeouts"] = static_cast<double>(stats.timeouts);
  state.counters["retransmits"] = static_cast<double>(stats.retransmits);
  state.counters["refusals"] = static_cast<double>(stats.refusals);
  state.counters["damaged_answers"] = static_cast<double>(stats.corrupt_received);
  state.counters["frames"] = static_cast<double>(stats.frames_sent);
  state.counters["failed"] = failure.empty() ? 0 : 1;
  state.SetLabel(failure.empty() ? "completed" : "failed: " + failure);
}
BENCHMARK(BM_NoisyLinkSolve)->ArgsProduct({{0, 3, 30}, {100, 70}})->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace radbake::bench
