// The final gather of a two-level solve: once the patches' radiosities B_s are solved, each
// receiving element's comes from its row of form factors to the patches,
//
//     B_e = E_e + ρ_e · Σ_s F_es · B_s,
//
// in integers only. The board keeps no state per element: the host streams a row (in pieces, if a
// frame cannot hold it), the accumulator sums it, and the element's radiosity goes straight back.
//
// Units as the solver's (southwell.h): B and E in LSB, ρ Q0.16, the row in block floating point
// (F_es = m_s · 2^-shift, m_s ≤ 2^shift, one shift per row).
//
// Exactness: each term m_s·B_s < 2^16 · 2^31, and at most 65535 of them: the sum is below 2^63,
// exact in a u64. ρ·Σ/2^shift is split into whole and fractional parts of Σ/2^shift so that no
// product exceeds 2^63; the fraction is floored to 2^-16 LSB, then the sum is rounded to the
// nearest LSB (halves up). So the result is within ½ LSB + 2^-16 LSB of the exact value, and a
// result above kRadiosityCeiling is clamped there and counted.
#pragma once

#include <stdint.h>

#include "solver/southwell.h"

namespace radbake::fw {

struct GatherAccumulator {
  uint64_t sum[kMaxChannels];  // Σ m_s · B_s per channel
  uint16_t received;           // entries summed so far, in order from patch 0
  uint8_t shift;
};

// What a row is gathered from: the solved patches' radiosities, [patch · channels + channel].
struct GatherSource {
  const uint32_t* radiosity;
  uint16_t patch_count;
  uint8_t channel_count;  // 1..kMaxChannels
};

inline GatherSource gather_source(const Solver& solver) { return {solver.radiosity, solver.patch_count, solver.channel_count}; }

enum class GatherError : uint8_t {
  none = 0,
  not_solved,    // no radiosities, or a channel count out of range
  out_of_order,  // a piece that does not continue the row where it ended
  bad_row,       // shift above kColumnShiftMax, a factor above 1, or a shift changing mid-row
  incomplete,    // finished before every patch was summed
};

const char* gather_error_name(GatherError error);

// Starts an element's row.
void gather_begin(GatherAccumulator& acc, uint8_t shift);

// Adds entries [offset, offset + count) of the row. The caller has checked offset must be where the last
// piece ended, and the piece must end within the patches.
GatherError gather_add(GatherAccumulator& acc, const GatherSource& source, uint16_t offset, const uint16_t* mantissas,
                       uint16_t count);

// B_e per channel from the complete row; *saturations counts channels clamped at the ceiling.
GatherError gather_finish(const GatherAccumulator& acc, const GatherSource& source, const uint16_t* reflectance_q16,
                          const uint32_t* emission, uint32_t* radiosity, uint32_t* saturations);

}  // namespace radbake::fw
