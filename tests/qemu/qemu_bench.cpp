// Figures of the firmware images under qemu-system-arm, for scripts/bench-qemu (not a test: it
// asserts nothing about speed). Each prints one JSON line.
//
//   radbake_qemu_bench count BOARD SCENE PATCHES SHOTS SHIFT
//     Boots the image with -icount shift=SHIFT and counting on, uploads SCENE (three channels;
//     `closed`: the benchmarks' closed scene, bench/bench_scenes.h, as scripts/bench-instructions
//     counts on the host; `sphere`: a sphere of equal patches, every one emitting, where every
//     factor is non-zero and every update moves B: the inner loop's ideal case) in the mode the
//     image's capacity picks, runs
//     SHOTS shots (tolerance 0, so the shot limit stops it) and converts the image's per-shot
//     SysTick ticks into instructions (target/instruction_counts.h). Only session_poll is inside a window: the
//     link, the frames and the session's request handling are outside, so a shot's count is the
//     solver's shot plus the session's few instructions of bookkeeping around it. Checks that
//     SysTick runs at the board's core clock under -icount, that every shot was counted, and
//     that the image's result is bit-identical to the in-process solve of the same scene, and
//     replays that solve in-process to say which path each receiver-channel update took.
//
//   radbake_qemu_bench link BOARD PATCHES RUNS
//     Times the resident upload (BEGIN_SCENE, PATCHES, every COLUMN) of the closed scene through
//     the real session, RUNS fresh boots without -icount (as a bake runs), and gives the wire
//     bytes sent per second of each and their median.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench_scenes.h"
#include "fixed/fixed_solve.h"
#include "analytic/analytic_scenes.h"
#include "solver/southwell.h"
#include "target/counts_file.h"
#include "target/instruction_counts.h"
#include "target/qemu_target.h"
#include "target/remote_solve.h"

namespace radbake {
namespace {

// A QEMU on a loaded two-core machine answers slowly: the tests' patience.
constexpr LinkOptions kPatientLink{std::chrono::milliseconds(2000), 8};

QuantisedScene bench_scene(const std::string& name, int patches) {
  if (name == "closed") return quantise(bench::closed_scene(patches, 0.9, 3));
  if (name == "sphere") {
    std::vector<double> reflectance, emission;
    for (int i = 0; i < patches; ++i)
      for (const double rho : {0.8, 0.7, 0.6}) reflectance.push_back(rho), emission.push_back(1.0);
    return quantise(sphere_enclosure(std::vector<double>(static_cast<std::size_t>(patches), 1.0), 3, reflectance, emission));
  }
  throw std::invalid_argument("SCENE '" + name + "': not closed or sphere");
}

// Which path the core's inner loop took, per receiver-channel, over a solve: replayed with the
// same core in-process (the image's solve is bit-identical, which count() checks).
struct UpdatePaths {
  std::uint64_t zero_factor = 0;  // m = 0: the update is skipped, only the carry is summed
  std::uint64_t moved = 0;        // m ≠ 0 and the update reached B (at least one LSB)
  std::uint64_t carry_only = 0;   // m ≠ 0 but below one LSB: only the carry changed
};

UpdatePaths replay_paths(const QuantisedScene& q, std::uint32_t shots, bool lookahead) {
  std::vector<std::uint32_t> arena(fw::solver_arena_bytes(q.patch_count, q.channel_count) / 4 + 1);
  fw::Solver s;
  fw::solver_init(s, reinterpret_cast<std::uint8_t*>(arena.data()), arena.size() * 4, q.patch_count, q.channel_count);
  for (std::uint16_t i = 0; i < q.patch_count; ++i)
    fw::solver_set_patch(s, i, q.area[i], &q.reflectance[i * q.channel_count], &q.emission[i * q.channel_count]);
  fw::solver_start(s, lookahead);
  UpdatePaths paths;
  const std::size_t values = std::size_t{q.patch_count} * q.channel_count;
  for (std::uint32_t k = 0; k < shots; ++k) {
    const FormFactorColumn column = q.column(fw::solver_next_shooter(s));
    const std::vector<std::uint32_t> before(s.radiosity, s.radiosity + values);
    fw::solver_shoot(s, column);
    for (std::size_t v = 0; v < values; ++v) {
      if (column.mantissa[v / q.channel_count] == 0) ++paths.zero_factor;
      else if (s.radiosity[v] != before[v]) ++paths.moved;
      else ++paths.carry_only;
    }
  }
  return paths;
}

int to_int(const char* text, const char* what, int low, int high) {
  char* end = nullptr;
  const long value = std::strtol(text, &end, 10);
  if (end == text || *end != '\0' || value < low || value > high)
    throw std::invalid_argument(std::string(what) + " '" + text + "': not a whole number in [" + std::to_string(low) + ", " +
                                std::to_string(high) + "]");
  return static_cast<int>(value);
}

// FNV-1a over the per-shot counts: equal digests on two runs mean every shot agreed.
std::uint64_t digest(const std::vector<std::int64_t>& values) {
  std::uint64_t h = 1469598103934665603ull;
  for (const std::int64_t v : values)
    for (int byte = 0; byte < 8; ++byte) h = (h ^ ((static_cast<std::uint64_t>(v) >> (8 * byte)) & 0xFFu)) * 1099511628211ull;
  return h;
}

int count(const std::string& board, const std::string& scene, int patches, int shots, int shift) {
  const QuantisedScene q = bench_scene(scene, patches);
  const CountsFile counts_file;
  QemuOptions options;
  options.icount_shift = shift;
  options.counts_file = counts_file.path();
  RemoteSolveOptions solve;
  solve.tolerance = 0;
  solve.max_shots = static_cast<std::uint32_t>(shots);
  FixedSolveResult got;
  protocol::SolveMode mode{};
  double expected_ratio = 0;
  {
    QemuMachine machine(QemuTarget{board}, options);
    expected_ratio = ticks_per_instruction(machine.board(), shift);
    TargetLink link(machine, kPatientLink);
    link.handshake();
    RemoteScene remote(link, q);
    mode = remote.mode();
    got = remote.solve(solve);
  }  // QEMU is gone: the counts file is complete
  const ShotCounts counts = counts_file.read();

  FixedSolveOptions twin_options;
  twin_options.tolerance = 0;
  twin_options.max_shots = solve.max_shots;
  twin_options.lookahead = solve.lookahead;
  const FixedSolveResult twin = solve_fixed(q, twin_options);
  if (got.radiosity_lsb != twin.radiosity_lsb || got.report.shots != twin.report.shots)
    throw std::runtime_error("qemu:" + board + " solved differently from the in-process solver: the counts are of another solve");
  const ShotInstructions shot = solve_instructions(counts, got.report.shots, expected_ratio, "qemu:" + board);

  const double n_shots = static_cast<double>(shot.per_shot.size());
  const double updates = n_shots * q.patch_count * q.channel_count;
  std::uint64_t raw_ticks = 0;
  for (const std::uint32_t t : counts.shot_ticks) raw_ticks += t;
  const auto [low, high] = std::minmax_element(shot.per_shot.begin(), shot.per_shot.end());
  const UpdatePaths paths = replay_paths(q, solve.max_shots, solve.lookahead);
  std::printf(
      "{\"board\": \"%s\", \"scene\": \"%s\", \"mode\": \"%s\", \"patches\": %d, \"channels\": %d, \"shots\": %zu, "
      "\"icount_shift\": %d, "
      "\"ticks_per_instruction\": %.6f, \"expected_ticks_per_instruction\": %.6f, \"empty_window\": %lld, "
      "\"worst_rounding\": %.3f, \"raw_ticks\": %llu, \"instructions\": %lld, \"per_shot\": %.2f, "
      "\"per_shot_min\": %lld, \"per_shot_max\": %lld, \"per_receiver_channel\": %.3f, \"per_nonzero_update\": %.3f, "
      "\"paths_per_shot\": {\"moved\": %.2f, \"carry_only\": %.2f, \"zero_factor\": %.2f}, \"digest\": \"%016llx\"}\n",
      board.c_str(), scene.c_str(), mode == protocol::SolveMode::resident ? "resident" : "streaming", patches, q.channel_count,
      shot.per_shot.size(), shift, shot.ticks_per_instruction, expected_ratio, static_cast<long long>(shot.empty_window),
      shot.worst_rounding, static_cast<unsigned long long>(raw_ticks), static_cast<long long>(shot.total()),
      static_cast<double>(shot.total()) / n_shots, static_cast<long long>(*low), static_cast<long long>(*high),
      static_cast<double>(shot.total()) / updates,
      static_cast<double>(shot.total()) / static_cast<double>(paths.moved + paths.carry_only),
      static_cast<double>(paths.moved) / n_shots, static_cast<double>(paths.carry_only) / n_shots,
      static_cast<double>(paths.zero_factor) / n_shots, static_cast<unsigned long long>(digest(shot.per_shot)));
  return 0;
}

int link_throughput(const std::string& board, int patches, int runs) {
  const QuantisedScene q = bench_scene("closed", patches);
  std::vector<double> rates;
  std::uint64_t bytes = 0, received = 0, frames = 0;
  for (int run = 0; run < runs; ++run) {
    QemuMachine machine(QemuTarget{board});
    TargetLink link(machine, kPatientLink);
    link.handshake();
    const LinkStats before = link.stats();
    const auto start = std::chrono::steady_clock::now();
    RemoteScene remote(link, q, TargetMode::resident);
    const std::chrono::duration<double> seconds = std::chrono::steady_clock::now() - start;
    bytes = link.stats().bytes_sent - before.bytes_sent;
    received = link.stats().bytes_received - before.bytes_received;
    frames = link.stats().frames_sent - before.frames_sent;
    if (link.stats().retransmits != before.retransmits)
      std::fprintf(stderr, "qemu:%s run %d: %llu retransmits\n", board.c_str(), run,
                   static_cast<unsigned long long>(link.stats().retransmits - before.retransmits));
    rates.push_back(static_cast<double>(bytes) / seconds.count());
  }
  std::vector<double> sorted = rates;
  std::sort(sorted.begin(), sorted.end());
  const double median = sorted.size() % 2 ? sorted[sorted.size() / 2]
                                          : (sorted[sorted.size() / 2 - 1] + sorted[sorted.size() / 2]) / 2;
  std::string each;
  for (const double r : rates) each += (each.empty() ? "" : ", ") + std::to_string(static_cast<long long>(std::lround(r)));
  std::printf(
      "{\"board\": \"%s\", \"patches\": %d, \"bytes_sent\": %llu, \"bytes_received\": %llu, \"frames\": %llu, "
      "\"bytes_per_second\": [%s], \"median_bytes_per_second\": %.0f}\n",
      board.c_str(), patches, static_cast<unsigned long long>(bytes), static_cast<unsigned long long>(received),
      static_cast<unsigned long long>(frames), each.c_str(), median);
  return 0;
}

}  // namespace
}  // namespace radbake

int main(int argc, char** argv) {
  const std::string usage = std::string("usage: ") + argv[0] +
                            " count BOARD closed|sphere PATCHES SHOTS SHIFT | link BOARD PATCHES RUNS";
  try {
    const std::string command = argc > 1 ? argv[1] : "";
    if (command == "count" && argc == 7)
      return radbake::count(argv[2], argv[3], radbake::to_int(argv[4], "PATCHES", 3, 4096),
                            radbake::to_int(argv[5], "SHOTS", 1, 1000000), radbake::to_int(argv[6], "SHIFT", 0, 10));
    if (command == "link" && argc == 5)
      return radbake::link_throughput(argv[2], radbake::to_int(argv[3], "PATCHES", 3, 4096),
                                      radbake::to_int(argv[4], "RUNS", 1, 100));
    std::fprintf(stderr, "%s\n", usage.c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", argv[0], e.what());
    return 1;
  }
}
