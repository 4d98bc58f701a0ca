// The fixed-point core on its own: exact integer results worked out by hand, the arena's edges,
// saturation, shooter choice and every refusal. Host-side scenes and bounds are in tests/fixed.
#include "solver/southwell.h"

#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <vector>

namespace radbake::fw {
namespace {

// A resident matrix for tests: column-major mantissas, one shift per column.
struct Columns {
  uint16_t n;
  std::vector<uint16_t> mantissa;  // [i * n + j] = F_ji
  std::vector<uint8_t> shift;
  int fetches = 0;

  explicit Columns(uint16_t patches, uint8_t s = 16) : n(patches), mantissa(size_t{patches} * patches), shift(patches, s) {}
  void set(uint16_t receiver, uint16_t shooter, uint16_t m) { mantissa[size_t{shooter} * n + receiver] = m; }
  ColumnSource source() { return {this, &Columns::fetch}; }
  static bool fetch(void* self, uint16_t shooter, FormFactorColumn* column) {
    auto* c = static_cast<Columns*>(self);
    ++c->fetches;
    *column = {c->mantissa.data() + size_t{shooter} * c->n, c->shift[shooter]};
    return true;
  }
};

// Static storage with guard bytes on both sides, as a board's arena would sit among other data.
struct GuardedArena {
  static constexpr size_t kGuard = 64;
  static constexpr uint8_t kPattern = 0xA5;
  alignas(8) std::array<uint8_t, 8192 + 2 * kGuard> bytes;
  GuardedArena() { bytes.fill(kPattern); }
  uint8_t* data() { return bytes.data() + kGuard; }
  bool guards_intact(size_t arena_bytes) const {
    for (size_t k = 0; k < kGuard; ++k)
      if (bytes[k] != kPattern || bytes[kGuard + arena_bytes + k] != kPattern) return false;
    return true;
  }
};

constexpr SolveLimits kToZero{0, 1000};

int capacity(size_t arena_bytes, uint8_t channels) {
  int n = 0;
  while (solver_arena_bytes(static_cast<uint16_t>(n + 1), channels) <= arena_bytes) ++n;
  return n;
}

Solver make(uint8_t* arena, size_t bytes, uint16_t n, uint8_t channels) {
  Solver s;
  EXPECT_EQ(solver_init(s, arena, bytes, n, channels), SolverError::none);
  return s;
}

void set(Solver& s, uint16_t i, uint32_t area, uint16_t rho, uint32_t e) {
  const uint16_t r[3] = {rho, rho, rho};
  const uint32_t em[3] = {e, e, e};
  ASSERT_EQ(solver_set_patch(s, i, area, r, em), SolverError::none);
}

TEST(SouthwellCore, ArenaSizeIsExactlyWhatTheSceneNeeds) {
  // Per patch: area word + B and ΔB words per channel + a Q0.16 reflectance and a carry per channel.
  EXPECT_EQ(solver_arena_bytes(10, 1), 10u * (4 + 8 + 2 + 2));
  EXPECT_EQ(solver_arena_bytes(10, 3), 10u * (4 + 24 + 6 + 6));
  EXPECT_EQ(solver_arena_bytes(1, 3), 4u + 24 + 8 + 8);  // six bytes rounded up to a word, twice
  EXPECT_EQ(solver_arena_bytes(0, 1), 0u);
  EXPECT_EQ(solver_arena_bytes(5, 4), 0u);
  // A grey scene fits more than twice the patches of an RGB one in the same 16 KiB.
  EXPECT_EQ(capacity(16384, 1), 1024);
  EXPECT_EQ(capacity(16384, 3), 409);
}

TEST(SouthwellCore, CapacityExactlyFilledWorksAndOneMoreIsRefusedWithoutTouchingMemory) {
  constexpr size_t kArena = 8192;
  constexpr uint8_t kChannels = 3;
  const auto capacity = static_cast<uint16_t>(radbake::fw::capacity(kArena, kChannels));
  ASSERT_EQ(capacity, 204);  // 40 bytes a patch

  GuardedArena refused;
  Solver too_big;
  EXPECT_EQ(solver_init(too_big, refused.data(), kArena, static_cast<uint16_t>(capacity + 1), kChannels),
            SolverError::arena_too_small);
  for (size_t k = 0; k < refused.bytes.size(); ++k) ASSERT_EQ(refused.bytes[k], GuardedArena::kPattern) << k;

  GuardedArena arena;
  Solver s = make(arena.data(), kArena, capacity, kChannels);
  Columns columns(capacity);
  for (uint16_t i = 0; i < capacity; ++i) {
    set(s, i, 1, 32768, i == 0 ? 1u << 20 : 0);
    for (uint16_t j = 0; j < capacity; ++j)
      if (j != i) columns.set(j, i, 65536 / capacity);  // a closed room: row sums just below 1
  }
  ASSERT_EQ(solver_start(s), SolverError::none);
  ASSERT_EQ(solver_run(s, {0, 2000}, columns.source()), SolverError::none);
  EXPECT_GT(solver_radiosity(s, capacity - 1, 2), 0u);  // the last patch was reached and written
  EXPECT_TRUE(arena.guards_intact(kArena));
}

TEST(SouthwellCore, OneShotIsTheExactProductRoundedToNearest) {
  alignas(4) uint8_t arena[256];
  Solver s = make(arena, sizeof arena, 3, 1);
  set(s, 0, 4, 0, 1000);   // the emitter
  set(s, 1, 2, 32768, 0);  // ρ = 1/2
  set(s, 2, 1, 49152, 0);  // ρ = 3/4
  ASSERT_EQ(solver_start(s), SolverError::none);
  EXPECT_EQ(s.report.emitted_power, 4000u);

  Columns columns(3);
  columns.set(1, 0, 16384);  // F_10 = 1/4: Δ = 1/2 · 1/4 · 1000 = 125 exactly
  columns.set(2, 0, 21);     // F_20 = 21/65536: Δ = 3/4 · 21/65536 · 1000 = 0.2403… → 0
  FormFactorColumn column{};
  ASSERT_TRUE(Columns::fetch(&columns, solver_next_shooter(s), &column));
  ASSERT_EQ(solver_shoot(s, column), SolverError::none);

  EXPECT_EQ(solver_radiosity(s, 0, 0), 1000u);
  EXPECT_EQ(solver_radiosity(s, 1, 0), 125u);
  EXPECT_EQ(solver_radiosity(s, 2, 0), 0u);
  EXPECT_EQ(s.unshot[0], 0u);
  EXPECT_EQ(s.unshot[1], 125u);
  // The update too small for one LSB is held in patch 2's carry, to 2^-16 LSB:
  // 3/4 · 21/65536 · 1000 = 15750 / 65536 LSB, and the residue is its energy A·carry.
  EXPECT_EQ(s.carry[2], 15750);
  EXPECT_EQ(s.carry[1], 0);
  EXPECT_EQ(s.report.residue_q16, 15750);
  EXPECT_EQ(s.report.unshot_power, 125u * 2);
  EXPECT_EQ(solver_next_shooter(s), 1);
}

// One shot from a unit-area emitter onto a receiver of area 8 with ρ = 1/2: the received value
// for a few emitter values and factors; the remainder is the receiver's carry, in 2^-16 LSB.
struct RoundingCase {
  uint32_t emission;
  uint16_t mantissa;  // F = mantissa / 65536
  uint32_t received;
  int16_t carry;
};

TEST(SouthwellCore, RoundsToNearestAndCarriesTheRemainder) {
  const RoundingCase cases[] = {
      {3, 65535, 1, 32767},   // 1.499977 → 1; 0.499977 LSB = 32766.5 → 32767 held back
      {5, 32768, 1, 16384},   // 1.25 → 1; 0.25 held back
      {6, 40960, 2, -8192},   // 1.875 → 2; 0.125 given in advance
      {6, 16384, 1, -16384},  // 0.75 → 1
      {2, 16384, 0, 16384},   // 0.25 → 0: nothing is lost, all of it waits in the carry
  };
  for (const RoundingCase& k : cases) {
    alignas(4) uint8_t arena[128];
    Solver s = make(arena, sizeof arena, 2, 1);
    set(s, 0, 1, 0, k.emission);
    set(s, 1, 8, 32768, 0);
    ASSERT_EQ(solver_start(s), SolverError::none);
    Columns columns(2);
    columns.set(1, 0, k.mantissa);
    ASSERT_EQ(solver_run(s, {0, 1}, columns.source()), SolverError::none);
    EXPECT_EQ(solver_radiosity(s, 1, 0), k.received) << k.emission << " " << k.mantissa;
    EXPECT_EQ(s.carry[1], k.carry) << k.emission << " " << k.mantissa;
    EXPECT_EQ(s.report.residue_q16, 8 * k.carry);
  }
}

TEST(SouthwellCore, UpdatesBelowOneLsbAddUpInsteadOfVanishing) {
  // Four emitters each give the receiver a quarter of an LSB: plain rounding would leave it at 0.
  alignas(4) uint8_t arena[256];
  Solver s = make(arena, sizeof arena, 5, 1);
  for (uint16_t i = 0; i < 4; ++i) set(s, i, 1, 0, 2);
  set(s, 4, 1, 32768, 0);
  ASSERT_EQ(solver_start(s), SolverError::none);
  Columns columns(5);
  for (uint16_t i = 0; i < 4; ++i) columns.set(4, i, 16384);  // ½ · ¼ · 2 = ¼ LSB a shot
  const uint32_t expected_b[4] = {0, 1, 1, 1};                // ¼ → 0, ½ → 1, ¾ → 1, 1 → 1
  const int16_t expected_carry[4] = {16384, -32768, -16384, 0};
  for (int shot = 0; shot < 4; ++shot) {
    ASSERT_EQ(solver_next_shooter(s), shot);
    FormFactorColumn column{};
    ASSERT_TRUE(Columns::fetch(&columns, solver_next_shooter(s), &column));
    ASSERT_EQ(solver_shoot(s, column), SolverError::none);
    EXPECT_EQ(solver_radiosity(s, 4, 0), expected_b[shot]) << shot;
    EXPECT_EQ(s.carry[4], expected_carry[shot]) << shot;
  }
  EXPECT_EQ(s.report.residue_q16, 0);  // exactly one LSB delivered, none held
}

TEST(SouthwellCore, ExactHalfRoundsAwayFromZero) {
  alignas(4) uint8_t arena[128];
  Solver s = make(arena, sizeof arena, 2, 1);
  set(s, 0, 1, 0, 1);
  set(s, 1, 2, 32768, 0);
  ASSERT_EQ(solver_start(s), SolverError::none);
  Columns columns(2, 0);
  columns.set(1, 0, 1);  // shift 0: F = 1; 1/2 · 1 · 1 = 0.5 → 1
  ASSERT_EQ(solver_run(s, {0, 1}, columns.source()), SolverError::none);
  EXPECT_EQ(solver_radiosity(s, 1, 0), 1u);
  EXPECT_EQ(s.carry[1], -32768);  // half an LSB given in advance: the most a carry can hold
}

TEST(SouthwellCore, SaturatesAtTheCeilingAndCountsEverySaturation) {
  alignas(4) uint8_t arena[128];
  Solver s = make(arena, sizeof arena, 2, 3);
  set(s, 0, 1, 65535, kRadiosityCeiling);
  set(s, 1, 1, 65535, kRadiosityCeiling - 10);
  ASSERT_EQ(solver_start(s), SolverError::none);
  Columns columns(2);
  columns.set(1, 0, 65535);
  columns.set(0, 1, 65535);
  ASSERT_EQ(solver_run(s, {0, 4}, columns.source()), SolverError::none);
  for (uint8_t c = 0; c < 3; ++c) {
    EXPECT_EQ(solver_radiosity(s, 0, c), kRadiosityCeiling);
    EXPECT_EQ(solver_radiosity(s, 1, c), kRadiosityCeiling);
  }
  // Shot 1 (patch 0 → 1) clamps B_1 and ΔB_1 in three channels: 6. Every later shot clamps only
  // the receiver's B: its ΔB was emptied when it last shot. 6 + 3 · 3, and never a wrapped value.
  EXPECT_EQ(s.report.shots, 4u);
  EXPECT_EQ(s.report.saturations, 15u);
  EXPECT_EQ(s.report.stop, StopReason::shot_limit);
}

TEST(SouthwellCore, ShootsTheLargestUnshotPowerNotTheLargestRadiosity) {
  alignas(4) uint8_t arena[256];
  Solver s = make(arena, sizeof arena, 3, 1);
  set(s, 0, 1, 0, 900);   // power 900
  set(s, 1, 10, 0, 100);  // power 1000: shoots first
  set(s, 2, 5, 0, 200);   // power 1000: tie with 1, lower index wins
  ASSERT_EQ(solver_start(s), SolverError::none);
  EXPECT_EQ(solver_next_shooter(s), 1);
  Columns columns(3);
  FormFactorColumn column{};
  ASSERT_TRUE(Columns::fetch(&columns, 1, &column));
  ASSERT_EQ(solver_shoot(s, column), SolverError::none);
  EXPECT_EQ(solver_next_shooter(s), 2);
  ASSERT_TRUE(Columns::fetch(&columns, 2, &column));
  ASSERT_EQ(solver_shoot(s, column), SolverError::none);
  EXPECT_EQ(solver_next_shooter(s), 0);
}

TEST(SouthwellCore, TiesGoToTheLowestIndexAtStartAndAfterEveryShot) {
  alignas(4) uint8_t arena[256];
  Solver s = make(arena, sizeof arena, 4, 1);
  set(s, 0, 2, 0, 3);  // power 6
  set(s, 1, 1, 0, 6);  // power 6: ties with patch 0 at the start
  set(s, 2, 3, 0, 1);  // power 3
  set(s, 3, 1, 0, 3);  // power 3: ties with patch 2 once 0 and 1 have shot
  ASSERT_EQ(solver_start(s), SolverError::none);
  Columns dark(4);  // no exchange: the order is the powers' alone
  const uint16_t expected[4] = {0, 1, 2, 3};
  for (uint16_t shooter : expected) {
    EXPECT_EQ(solver_next_shooter(s), shooter);
    FormFactorColumn column{};
    ASSERT_TRUE(Columns::fetch(&dark, solver_next_shooter(s), &column));
    ASSERT_EQ(solver_shoot(s, column), SolverError::none);
  }
  EXPECT_EQ(s.report.unshot_power, 0u);
}

TEST(SouthwellCore, AShooterThatSeesItselfReceivesItsOwnLight) {
  // A concave patch (a sphere's cap) has F_ii > 0: its unshot radiosity is emptied first, then
  // the shot lands on it like on any receiver.
  alignas(4) uint8_t arena[64];
  Solver s = make(arena, sizeof arena, 1, 1);
  set(s, 0, 1, 32768, 1000);
  ASSERT_EQ(solver_start(s), SolverError::none);
  Columns self(1);
  self.set(0, 0, 32768);  // F_00 = ½
  FormFactorColumn column{};
  ASSERT_TRUE(Columns::fetch(&self, 0, &column));
  ASSERT_EQ(solver_shoot(s, column), SolverError::none);
  EXPECT_EQ(solver_radiosity(s, 0, 0), 1250u);  // 1000 + ½·½·1000
  EXPECT_EQ(s.unshot[0], 250u);
}

TEST(SouthwellCore, ArenaArraysAreDisjointAndInside) {
  alignas(4) uint8_t arena[2048];
  for (uint8_t channels = 1; channels <= 3; ++channels) {
    const uint16_t n = 7;  // odd: the 16-bit arrays need padding to stay word aligned
    Solver s = make(arena, sizeof arena, n, channels);
    const size_t values = size_t{n} * channels;
    struct Range {
      const void* begin;
      size_t bytes;
    };
    const Range ranges[] = {
        {s.area, n * 4u}, {s.radiosity, values * 4}, {s.unshot, values * 4}, {s.reflectance, values * 2}, {s.carry, values * 2}};
    const auto* first = arena;
    const auto* last = arena + solver_arena_bytes(n, channels);
    for (size_t a = 0; a < 5; ++a) {
      const auto* begin = static_cast<const uint8_t*>(ranges[a].begin);
      EXPECT_GE(begin, first);
      EXPECT_LE(begin + ranges[a].bytes, last);
      EXPECT_EQ(reinterpret_cast<uintptr_t>(begin) % (a < 3 ? 4 : 2), 0u);
      for (size_t b = a + 1; b < 5; ++b) {
        const auto* other = static_cast<const uint8_t*>(ranges[b].begin);
        EXPECT_TRUE(begin + ranges[a].bytes <= other || other + ranges[b].bytes <= begin) << a << " overlaps " << b;
      }
    }
  }
}

TEST(SouthwellCore, SinglePatchAndZeroEmissionStopAtOnce) {
  alignas(4) uint8_t arena[64];
  Solver one = make(arena, sizeof arena, 1, 1);
  set(one, 0, 7, 60000, 1234);
  ASSERT_EQ(solver_start(one), SolverError::none);
  Columns self(1);  // F_00 = 0: a flat patch does not see itself
  ASSERT_EQ(solver_run(one, kToZero, self.source()), SolverError::none);
  EXPECT_EQ(one.report.stop, StopReason::converged);
  EXPECT_EQ(one.report.shots, 1u);
  EXPECT_EQ(solver_radiosity(one, 0, 0), 1234u);
  EXPECT_EQ(one.report.unshot_power, 0u);

  alignas(4) uint8_t arena3[256];
  Solver dark = make(arena3, sizeof arena3, 3, 3);
  for (uint16_t i = 0; i < 3; ++i) set(dark, i, 1, 50000, 0);
  ASSERT_EQ(solver_start(dark), SolverError::none);
  Columns columns(3);
  ASSERT_EQ(solver_run(dark, kToZero, columns.source()), SolverError::none);
  EXPECT_EQ(dark.report.stop, StopReason::converged);
  EXPECT_EQ(dark.report.shots, 0u);
  EXPECT_EQ(columns.fetches, 0);
  for (uint16_t i = 0; i < 3; ++i) EXPECT_EQ(solver_radiosity(dark, i, 1), 0u);
}

TEST(SouthwellCore, ShotLimitStopsAndSaysSo) {
  alignas(4) uint8_t arena[256];
  Solver s = make(arena, sizeof arena, 2, 1);
  set(s, 0, 1, 60000, 1u << 20);
  set(s, 1, 1, 60000, 0);
  ASSERT_EQ(solver_start(s), SolverError::none);
  Columns columns(2);
  columns.set(1, 0, 60000);
  columns.set(0, 1, 60000);
  ASSERT_EQ(solver_run(s, {0, 5}, columns.source()), SolverError::none);
  EXPECT_EQ(s.report.shots, 5u);
  EXPECT_EQ(s.report.stop, StopReason::shot_limit);
  EXPECT_GT(s.report.unshot_power, 0u);
}

TEST(SouthwellCore, RefusesWhatItCannotHold) {
  alignas(4) uint8_t arena[256];
  Solver s;
  EXPECT_EQ(solver_init(s, arena, sizeof arena, 0, 1), SolverError::bad_patch_count);
  EXPECT_EQ(solver_init(s, arena, sizeof arena, 2, 0), SolverError::bad_channel_count);
  EXPECT_EQ(solver_init(s, arena, sizeof arena, 2, 4), SolverError::bad_channel_count);
  EXPECT_EQ(solver_init(s, nullptr, 0, 2, 1), SolverError::arena_too_small);

  s = make(arena, sizeof arena, 2, 1);
  const uint16_t rho[1] = {100};
  const uint32_t e[1] = {10};
  const uint32_t too_bright[1] = {kRadiosityCeiling + 1u};
  EXPECT_EQ(solver_set_patch(s, 2, 1, rho, e), SolverError::bad_patch_index);
  EXPECT_EQ(solver_set_patch(s, 0, 0, rho, e), SolverError::bad_area);
  EXPECT_EQ(solver_set_patch(s, 0, 1, rho, too_bright), SolverError::bad_emission);
  EXPECT_EQ(solver_set_patch(s, 0, 1, rho, e), SolverError::none);
  EXPECT_EQ(solver_start(s), SolverError::bad_area);  // patch 1 never set

  Columns columns(2);
  EXPECT_EQ(solver_run(s, kToZero, columns.source()), SolverError::not_started);
  EXPECT_EQ(solver_set_patch(s, 1, 0x80000000u, rho, e), SolverError::none);
  EXPECT_EQ(solver_start(s), SolverError::bad_area);  // Σ area above 2^31

  EXPECT_EQ(solver_set_patch(s, 1, 1, rho, e), SolverError::none);
  ASSERT_EQ(solver_start(s), SolverError::none);
  const FormFactorColumn bad_shift{columns.mantissa.data(), static_cast<uint8_t>(kColumnShiftMax + 1)};
  EXPECT_EQ(solver_shoot(s, bad_shift), SolverError::bad_column);
  EXPECT_EQ(s.report.stop, StopReason::error);

  ASSERT_EQ(solver_start(s), SolverError::none);
  const ColumnSource broken{nullptr, [](void*, uint16_t, FormFactorColumn*) { return false; }};
  EXPECT_EQ(solver_run(s, kToZero, broken), SolverError::column_unavailable);
  EXPECT_EQ(s.report.error, SolverError::column_unavailable);
}

TEST(SouthwellCore, ColumnValidationRejectsFactorsAboveOne) {
  const uint16_t ok[3] = {0, 256, 256};
  const uint16_t above[3] = {0, 257, 1};
  EXPECT_TRUE(form_factor_column_valid({ok, 8}, 3));
  EXPECT_FALSE(form_factor_column_valid({above, 8}, 3));
  EXPECT_FALSE(form_factor_column_valid({ok, static_cast<uint8_t>(kColumnShiftMax + 1)}, 3));
  EXPECT_FALSE(form_factor_column_valid({nullptr, 16}, 3));
}

TEST(SouthwellCore, SameInputsGiveBitIdenticalResults) {
  constexpr uint16_t n = 40;
  Columns columns(n);
  uint32_t state = 12345;  // a small LCG: the test must not depend on the library's RNG
  auto next = [&] { return state = state * 1664525u + 1013904223u; };
  for (uint16_t i = 0; i < n; ++i)
    for (uint16_t j = 0; j < n; ++j)
      if (i != j) columns.set(j, i, static_cast<uint16_t>(next() % 1500));
  auto solve = [&](std::vector<uint32_t>& out) {
    alignas(4) static uint8_t arena[4096];
    std::memset(arena, 0x5A, sizeof arena);  // leftovers must not matter
    Solver s = make(arena, sizeof arena, n, 3);
    uint32_t seed = 99;
    for (uint16_t i = 0; i < n; ++i) {
      seed = seed * 1103515245u + 12345u;
      const uint16_t rho[3] = {static_cast<uint16_t>(seed >> 17), static_cast<uint16_t>(seed >> 16), 40000};
      const uint32_t e[3] = {i % 7 == 0 ? seed >> 4 : 0, i % 5 == 0 ? 1000u : 0, 7};
      EXPECT_EQ(solver_set_patch(s, i, 1 + (seed >> 24), rho, e), SolverError::none);
    }
    EXPECT_EQ(solver_start(s), SolverError::none);
    EXPECT_EQ(solver_run(s, {0, 500}, columns.source()), SolverError::none);
    out.assign(s.radiosity, s.radiosity + n * 3);
    out.push_back(s.report.shots);
    out.push_back(static_cast<uint32_t>(s.report.residue_q16));
  };
  std::vector<uint32_t> first, second;
  solve(first);
  solve(second);
  EXPECT_EQ(first, second);
}

}  // namespace
}  // namespace radbake::fw
