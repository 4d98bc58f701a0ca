#include "southwell.h"

namespace radbake::fw {
namespace {

constexpr size_t align4(size_t bytes) { return (bytes + 3u) & ~static_cast<size_t>(3u); }
constexpr uint32_t kNoPatch = 0xFFFFFFFFu;

// Saturating add: the ceiling is where the host's scale guarantees we never are; if we are,
// clamping keeps the result ordered and the count says so.
inline uint32_t add_saturating(uint32_t a, uint32_t b, uint32_t& saturations) {
  const uint32_t room = kRadiosityCeiling - a;  // a ≤ ceiling always holds
  if (b > room) {
    ++saturations;
    return kRadiosityCeiling;
  }
  return a + b;
}

// Σ_c ΔB_c · A for one patch; below 2^64 by the limits in fixed_point.h.
inline uint64_t patch_power(const Solver& s, uint32_t j) {
  const uint32_t* unshot = s.unshot + j * s.channel_count;
  uint64_t power = 0;
  for (uint8_t c = 0; c < s.channel_count; ++c) power += static_cast<uint64_t>(unshot[c]) * s.area[j];
  return power;
}

// floor(value · fraction / 2^32) without a 128-bit product.
inline uint64_t scale_by_fraction(uint64_t value, fraction_q32 fraction) {
  const uint64_t high = (value >> 32) * fraction;
  const uint64_t low = ((value & 0xFFFFFFFFull) * fraction) >> 32;
  return high + low;
}

}  // namespace

const char* solver_error_name(SolverError error) {
  switch (error) {
    case SolverError::none: return "none";
    case SolverError::bad_patch_count: return "bad patch count";
    case SolverError::bad_channel_count: return "bad channel count";
    case SolverError::arena_too_small: return "scene does not fit the target's memory";
    case SolverError::bad_patch_index: return "patch index out of range";
    case SolverError::bad_area: return "bad patch area";
    case SolverError::bad_emission: return "emission above the radiosity ceiling";
    case SolverError::not_started: return "solver not started";
    case SolverError::bad_column: return "invalid form-factor column";
    case SolverError::column_unavailable: return "form-factor column unavailable";
  }
  return "unknown";
}

const char* stop_reason_name(StopReason reason) {
  switch (reason) {
    case StopReason::running: return "running";
    case StopReason::converged: return "converged";
    case StopReason::shot_limit: return "shot limit";
    case StopReason::error: return "error";
  }
  return "unknown";
}

size_t solver_arena_bytes(uint16_t patch_count, uint8_t channel_count) {
  if (patch_count == 0 || channel_count == 0 || channel_count > kMaxChannels) return 0;
  const size_t n = patch_count;
  const size_t values = n * channel_count;
  return n * sizeof(uint32_t)                      // area
         + 2 * values * sizeof(uint32_t)           // radiosity, unshot
         + 2 * align4(values * sizeof(uint16_t));  // reflectance, carry
}

SolverError solver_init(Solver& s, uint8_t* arena, size_t arena_bytes, uint16_t patch_count, uint8_t channel_count) {
  s = Solver{};
  if (patch_count == 0) return SolverError::bad_patch_count;
  if (channel_count == 0 || channel_count > kMaxChannels) return SolverError::bad_channel_count;
  const size_t needed = solver_arena_bytes(patch_count, channel_count);
  if (arena == nullptr || needed > arena_bytes) return SolverError::arena_too_small;

  for (size_t k = 0; k < needed; ++k) arena[k] = 0;
  const size_t values = static_cast<size_t>(patch_count) * channel_count;
  s.patch_count = patch_count;
  s.channel_count = channel_count;
  s.area = static_cast<uint32_t*>(static_cast<void*>(arena));  // 4-aligned by contract
  s.radiosity = s.area + patch_count;
  s.unshot = s.radiosity + values;
  s.reflectance = static_cast<uint16_t*>(static_cast<void*>(s.unshot + values));
  s.carry = static_cast<int16_t*>(static_cast<void*>(arena + (needed - align4(values * sizeof(int16_t)))));
  return SolverError::none;
}

SolverError solver_set_patch(Solver& s, uint16_t index, uint32_t area, const uint16_t* reflectance_q16,
                             const uint32_t* emission) {
  s.started = false;
  if (index >= s.patch_count) return SolverError::bad_patch_index;
  if (area == 0) return SolverError::bad_area;
  for (uint8_t c = 0; c < s.channel_count; ++c) {
    if (emission[c] > kRadiosityCeiling) return SolverError::bad_emission;
  }
  const uint32_t base = static_cast<uint32_t>(index) * s.channel_count;
  s.area[index] = area;
  for (uint8_t c = 0; c < s.channel_count; ++c) {
    s.reflectance[base + c] = reflectance_q16[c];
    s.radiosity[base + c] = emission[c];
    s.unshot[base + c] = emission[c];
    s.carry[base + c] = 0;
  }
  return SolverError::none;
}

SolverError solver_start(Solver& s, bool lookahead) {
  s.started = false;
  if (s.patch_count == 0) return SolverError::bad_patch_count;
  uint64_t area_total = 0;
  uint64_t emitted = 0;
  // The two largest unshot powers, lowest index first on ties.
  uint32_t best = kNoPatch, runner_up = kNoPatch;
  uint64_t best_power = 0, runner_up_power = 0;
  for (uint32_t j = 0; j < s.patch_count; ++j) {
    if (s.area[j] == 0) return SolverError::bad_area;  // never set
    area_total += s.area[j];
    if (area_total > kAreaTotalMax) return SolverError::bad_area;
    const uint64_t power = patch_power(s, j);
    emitted += power;
    if (best == kNoPatch || power > best_power) {
      runner_up = best, runner_up_power = best_power;
      best = j, best_power = power;
    } else if (runner_up == kNoPatch || power > runner_up_power) {
      runner_up = j, runner_up_power = power;
    }
  }
  s.area_total = area_total;
  s.lookahead = lookahead && s.patch_count > 1;
  s.next_shooter = static_cast<uint16_t>(best);
  s.following_shooter = static_cast<uint16_t>(s.lookahead ? runner_up : best);
  s.report = SolveReport{};
  s.report.emitted_power = emitted;
  s.report.unshot_power = emitted;
  s.started = true;
  return SolverError::none;
}

uint16_t solver_next_shooter(const Solver& s) { return s.next_shooter; }

bool solver_done(Solver& s, const SolveLimits& limits) {
  if (s.report.stop == StopReason::error) return true;
  if (s.report.unshot_power <= scale_by_fraction(s.report.emitted_power, limits.tolerance)) {
    s.report.stop = StopReason::converged;
    return true;
  }
  if (s.report.shots >= limits.max_shots) {
    s.report.stop = StopReason::shot_limit;
    return true;
  }
  s.report.stop = StopReason::running;
  return false;
}

// The one pass per shot: every receiver j takes ρ_j·F_ji·ΔB_i per channel, and its new unshot
// power is compared for the next shooter in the same visit.
//
// Per channel p = (ρ_q16 · m_j) · ΔB_i is the exact update in units of 2^-(16+shift) LSB: ρ·m < 2^32
// and ΔB_i < 2^31, so p < 2^63; and m ≤ 2^shift keeps p / 2^shift ≤ 2^47. That is taken to the
// nearest 2^-16 LSB, the receiver's carry added, and the sum rounded to the nearest LSB (halves
// up); what is left over becomes the new carry.
SolverError solver_shoot(Solver& s, const FormFactorColumn& column) {
  if (!s.started) return SolverError::not_started;
  if (column.mantissa == nullptr || column.shift > kColumnShiftMax) {
    s.report.stop = StopReason::error;
    s.report.error = SolverError::bad_column;
    return SolverError::bad_column;
  }
  const uint8_t channels = s.channel_count;
  const uint32_t shooter = s.next_shooter;
  uint32_t shot[kMaxChannels] = {0, 0, 0};
  for (uint8_t c = 0; c < channels; ++c) {
    shot[c] = s.unshot[shooter * channels + c];
    s.unshot[shooter * channels + c] = 0;
  }

  const uint8_t shift = column.shift;
  const uint64_t half_q16 = shift == 0 ? 0 : 1ull << (shift - 1u);
  // A factor above 1 cannot come from a valid column (sessions check them on receipt); if one
  // does, clamping it keeps every product in range, and the report counts it as a saturation.
  const uint32_t mantissa_max = shift >= 16 ? 0xFFFFu : 1u << shift;
  uint64_t unshot_total = 0;
  uint64_t best_power = 0;
  uint32_t best = kNoPatch;
  // With lookahead the patch after this shot is already chosen: it is not a candidate again.
  const uint32_t scheduled = s.lookahead ? s.following_shooter : kNoPatch;
  int64_t residue_q16 = 0;

  for (uint32_t j = 0; j < s.patch_count; ++j) {
    uint32_t m = column.mantissa[j];
    if (m > mantissa_max) {
      m = mantissa_max;
      ++s.report.saturations;
    }
    const uint32_t base = j * channels;
    int32_t carry_sum = 0;  // |each| ≤ 2^15: three channels fit
    for (uint8_t c = 0; c < channels; ++c) {
      if (m != 0) {
        const uint32_t rho_m = static_cast<uint32_t>(s.reflectance[base + c]) * m;
        const uint64_t p = static_cast<uint64_t>(rho_m) * shot[c];
        const int64_t exact_q16 = static_cast<int64_t>((p + half_q16) >> shift);
        const int64_t held_q16 = exact_q16 + s.carry[base + c];  // ≥ −2^15
        const uint32_t delta = static_cast<uint32_t>((held_q16 + 0x8000) >> 16);
        s.carry[base + c] = static_cast<int16_t>(held_q16 - (static_cast<int64_t>(delta) << 16));
        if (delta != 0) {
          s.radiosity[base + c] = add_saturating(s.radiosity[base + c], delta, s.report.saturations);
          s.unshot[base + c] = add_saturating(s.unshot[base + c], delta, s.report.saturations);
        }
      }
      carry_sum += s.carry[base + c];
    }
    residue_q16 += static_cast<int64_t>(carry_sum) * s.area[j];
    const uint64_t power = patch_power(s, j);
    unshot_total += power;
    if (j != scheduled && (best == kNoPatch || power > best_power)) {
      best_power = power;
      best = j;
    }
  }

  if (s.lookahead) {
    s.next_shooter = s.following_shooter;
    s.following_shooter = static_cast<uint16_t>(best);
  } else {
    s.next_shooter = static_cast<uint16_t>(best);
    s.following_shooter = s.next_shooter;
  }
  s.report.unshot_power = unshot_total;
  s.report.residue_q16 = residue_q16;
  ++s.report.shots;
  return SolverError::none;
}

SolverError solver_run(Solver& s, const SolveLimits& limits, const ColumnSource& source) {
  if (!s.started) return SolverError::not_started;
  // Bounded: every iteration either stops or adds one shot, and shots ≥ max_shots stops.
  while (!solver_done(s, limits)) {
    FormFactorColumn column{nullptr, 0};
    if (source.fetch == nullptr || !source.fetch(source.context, s.next_shooter, &column)) {
      s.report.stop = StopReason::error;
      s.report.error = SolverError::column_unavailable;
      return SolverError::column_unavailable;
    }
    const SolverError error = solver_shoot(s, column);
    if (error != SolverError::none) return error;
  }
  return s.report.error;
}

}  // namespace radbake::fw
