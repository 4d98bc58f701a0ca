// A fixed amount of fixed-point solver work for instruction counting under callgrind
// (scripts/bench-instructions): the same binary and inputs give the same count on every run.
// Usage: radbake_count_updates PATCHES CHANNELS SHOTS — prints the receiver-channel updates done.
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "bench_scenes.h"
#include "solver/southwell.h"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: %s PATCHES CHANNELS SHOTS\n", argv[0]);
    return 2;
  }
  const int n = std::atoi(argv[1]), channels = std::atoi(argv[2]);
  const auto shots = static_cast<std::uint32_t>(std::atol(argv[3]));
  const radbake::QuantisedScene q = radbake::quantise(radbake::bench::closed_scene(n, 0.9, channels));
  std::vector<std::uint32_t> arena(radbake::fw::solver_arena_bytes(q.patch_count, q.channel_count) / 4 + 1);
  radbake::fw::Solver s;
  radbake::fw::solver_init(s, reinterpret_cast<std::uint8_t*>(arena.data()), arena.size() * 4, q.patch_count, q.channel_count);
  for (std::uint16_t i = 0; i < q.patch_count; ++i)
    radbake::fw::solver_set_patch(s, i, q.area[i], &q.reflectance[i * q.channel_count], &q.emission[i * q.channel_count]);
  radbake::fw::solver_start(s);
  std::uint64_t nonzero = 0;
  for (std::uint32_t k = 0; k < shots; ++k) {
    const radbake::FormFactorColumn column = q.column(radbake::fw::solver_next_shooter(s));
    for (int j = 0; j < n; ++j) nonzero += column.mantissa[j] != 0;
    radbake::fw::solver_shoot(s, column);
  }
  std::printf("%llu %llu %u\n", static_cast<unsigned long long>(shots) * n * channels,
              static_cast<unsigned long long>(nonzero) * channels, s.report.shots);
  return 0;
}
