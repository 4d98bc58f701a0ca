// GATHER and GATHERED: the final gather of a two-level solve (firmware/solver/gather.h), after a
// solve is done. The target keeps nothing per element: each GATHER carries rows of form factors
// from elements to the solved patches, and GATHERED carries those elements' radiosities back.
//
//   GATHER:   first u32 (the first row's element), rows u16, offset u16, count u16, then `rows`
//             records of: shift u8 (top bit: kColumnZeroRuns), reflectance u16 × channels,
//             emission u32 × channels, body_bytes u16, body (count entries from offset on, dense
//             mantissas u16 or zero runs, as COLUMN's: protocol/messages.h).
//             Several rows: each whole (offset 0, count the patch count). One row may come in
//             pieces in order (offset where the last ended, the same element and shift); a piece
//             at offset 0 starts the row again, so a host may resend a row from the start.
//   GATHERED: first u32, rows u16, complete u8 (1: the rows are done and their radiosities follow;
//             0: a piece was taken), channels u8, saturations u32 (of this frame), then when
//             complete rows × channels radiosities u32.
#pragma once

#include <stddef.h>
#include <stdint.h>

namespace radbake::protocol {

inline constexpr size_t kGatherHeaderBytes = 10;
// A target builds GATHERED in a buffer of its session's own: at most this many bytes, whatever its
// max_payload (which bounds it too).
inline constexpr size_t kGatheredPayloadMax = 256;
inline constexpr size_t kGatheredHeaderBytes = 12;

struct GatherHeader {
  uint32_t first;
  uint16_t rows;
  uint16_t offset;
  uint16_t count;
};

constexpr size_t gather_record_header_bytes(uint8_t channels) { return 1u + 6u * channels + 2u; }

// One row record, its body still encoded.
struct GatherRecord {
  uint8_t shift;  // 0..kColumnShiftMax
  bool zero_runs;
  uint16_t reflectance[3];
  uint32_t emission[3];
  const uint8_t* body;
  uint16_t body_bytes;
};

// Reads a GATHER payload: the header, then each record, checking every length before handing it out.
class GatherReader {
 public:
  GatherReader(const uint8_t* payload, size_t size, uint8_t channels) : data_(payload), size_(size), channels_(channels) {}
  bool header(GatherHeader* h);
  // The next record; false when the payload has no whole record left (done() then says whether
  // it ended exactly after the last one).
  bool next(GatherRecord* r);
  bool done() const { return ok_ && at_ == size_; }

 private:
  const uint8_t* data_;
  size_t size_;
  uint8_t channels_;
  size_t at_ = 0;
  bool ok_ = true;
};

struct GatheredHeader {
  uint32_t first;
  uint16_t rows;
  uint8_t complete;
  uint8_t channels;
  uint32_t saturations;
};

size_t encode(const GatherHeader& m, uint8_t* out, size_t capacity);
size_t encode(const GatheredHeader& m, uint8_t* out, size_t capacity);
bool decode(const uint8_t* in, size_t size, GatheredHeader* m);  // the header; the values follow

// Rows of `channels` whose GATHERED a target with this max_payload can answer in one frame.
constexpr uint16_t gathered_rows_per_payload(size_t max_payload, uint8_t channels) {
  const size_t payload = max_payload < kGatheredPayloadMax ? max_payload : kGatheredPayloadMax;
  if (payload <= kGatheredHeaderBytes) return 0;
  return static_cast<uint16_t>((payload - kGatheredHeaderBytes) / (4u * channels));
}

}  // namespace radbake::protocol
