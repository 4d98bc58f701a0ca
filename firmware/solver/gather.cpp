#include "solver/gather.h"

namespace radbake::fw {
namespace {

bool usable(const GatherSource& s) { return s.radiosity != nullptr && s.channel_count != 0 && s.channel_count <= kMaxChannels; }

}  // namespace

const char* gather_error_name(GatherError error) {
  switch (error) {
    case GatherError::none: return "none";
    case GatherError::not_solved: return "no solve to gather from";
    case GatherError::out_of_order: return "row piece out of order";
    case GatherError::bad_row: return "invalid gather row";
    case GatherError::incomplete: return "gather row incomplete";
  }
  return "unknown";
}

void gather_begin(GatherAccumulator& acc, uint8_t shift) {
  acc = GatherAccumulator{};
  acc.shift = shift;
}

GatherError gather_add(GatherAccumulator& acc, const GatherSource& source, uint16_t offset, const uint16_t* mantissas,
                       uint16_t count) {
  if (!usable(source)) return GatherError::not_solved;
  if (acc.shift > kColumnShiftMax || mantissas == nullptr) return GatherError::bad_row;
  if (offset != acc.received || count > source.patch_count - offset) return GatherError::out_of_order;
  const uint32_t one = acc.shift >= 16 ? 0xFFFFu : 1u << acc.shift;
  const uint8_t channels = source.channel_count;
  for (uint32_t k = 0; k < count; ++k) {
    const uint32_t m = mantissas[k];
    if (m > one) return GatherError::bad_row;
    if (m == 0) continue;
    const uint32_t* b = source.radiosity + (offset + k) * channels;
    for (uint8_t c = 0; c < channels; ++c) acc.sum[c] += static_cast<uint64_t>(m) * b[c];
  }
  acc.received = static_cast<uint16_t>(offset + count);
  return GatherError::none;
}

GatherError gather_finish(const GatherAccumulator& acc, const GatherSource& source, const uint16_t* reflectance_q16,
                          const uint32_t* emission, uint32_t* radiosity, uint32_t* saturations) {
  if (!usable(source)) return GatherError::not_solved;
  if (acc.received != source.patch_count) return GatherError::incomplete;
  const uint8_t shift = acc.shift;
  const uint64_t fraction_mask = (1ull << shift) - 1u;
  for (uint8_t c = 0; c < source.channel_count; ++c) {
    const uint64_t whole = acc.sum[c] >> shift;            // < 2^47
    const uint64_t fraction = acc.sum[c] & fraction_mask;  // < 2^46
    const uint64_t rho = reflectance_q16[c];               // < 2^16
    // ρ·whole < 2^63 (whole is below 2^47); ρ·fraction < 2^62, floored to 2^-16 LSB.
    const uint64_t gathered_q16 = rho * whole + ((rho * fraction) >> shift);
    const uint64_t value = static_cast<uint64_t>(emission[c]) + ((gathered_q16 + 0x8000u) >> 16);
    if (value > kRadiosityCeiling) {
      radiosity[c] = kRadiosityCeiling;
      ++*saturations;
    } else {
      radiosity[c] = static_cast<uint32_t>(value);
    }
  }
  return GatherError::none;
}

}  // namespace radbake::fw
