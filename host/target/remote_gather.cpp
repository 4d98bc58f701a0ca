#include "target/remote_gather.h"

#include <algorithm>

#include "radbake/protocol/gather.h"
#include "radbake/protocol/wire.h"

namespace radbake {
namespace {

using protocol::MessageType;

// A row's record: its header and body from `offset`, at most `capacity` bytes in all; *count is
// the entries it covers (0: not even one fits).
std::vector<std::uint8_t> record(const QuantisedRows& q, std::uint32_t e, std::uint16_t offset, std::size_t capacity,
                                 std::uint16_t* count) {
  const std::uint8_t c = q.channel_count;
  const std::size_t head = protocol::gather_record_header_bytes(c);
  *count = 0;
  if (capacity <= head + 1) return {};
  const std::uint16_t available = static_cast<std::uint16_t>(q.patch_count - offset);
  const std::uint16_t* m = q.row(e) + offset;
  const std::size_t room = std::min<std::size_t>(capacity - head, 0xFFFF);
  std::vector<std::uint8_t> zr(room);
  std::uint16_t zr_count = 0;
  const std::size_t zr_bytes = protocol::encode_zero_runs(m, available, zr.data(), room, &zr_count);
  const std::uint16_t dense_count = static_cast<std::uint16_t>(std::min<std::size_t>(available, room / 2));
  // Zero runs when they cover at least as many entries in fewer bytes an entry.
  const bool use_zr = zr_count > 0 && zr_count >= dense_count &&
                      zr_bytes * std::max<std::size_t>(dense_count, 1) <= 2u * dense_count * std::max<std::size_t>(zr_count, 1);
  const std::uint16_t n = use_zr ? zr_count : dense_count;
  if (n == 0) return {};
  const std::size_t body = use_zr ? zr_bytes : 2u * n;
  std::vector<std::uint8_t> out(head + body);
  protocol::WireWriter w(out.data(), out.size());
  w.u8(static_cast<std::uint8_t>(q.shift[e] | (use_zr ? protocol::kColumnZeroRuns : 0)));
  for (std::uint8_t ch = 0; ch < c; ++ch) w.u16(q.reflectance[std::size_t{e} * c + ch]);
  for (std::uint8_t ch = 0; ch < c; ++ch) w.u32(q.emission[std::size_t{e} * c + ch]);
  w.u16(static_cast<std::uint16_t>(body));
  if (use_zr) w.bytes(zr.data(), body);
  else
    for (std::uint16_t k = 0; k < n; ++k) w.u16(m[k]);
  *count = n;
  return out;
}

std::vector<std::uint8_t> header(std::uint32_t first, std::uint16_t rows, std::uint16_t offset, std::uint16_t count) {
  std::vector<std::uint8_t> out(protocol::kGatherHeaderBytes);
  protocol::encode(protocol::GatherHeader{first, rows, offset, count}, out.data(), out.size());
  return out;
}

// GATHERED for these rows; the radiosities appended to `out` when complete.
bool answer(const Answer& a, std::uint32_t first, std::uint16_t rows, std::uint8_t channels, GatherResult& out) {
  protocol::GatheredHeader h{};
  if (a.type != MessageType::gathered || !protocol::decode(a.payload.data(), a.payload.size(), &h) || h.first != first ||
      h.rows != rows || h.channels != channels)
    throw LinkError("GATHER answered with a malformed or mismatched GATHERED");
  out.saturations += h.saturations;
  if (!h.complete) return false;
  protocol::WireReader r(a.payload.data() + protocol::kGatheredHeaderBytes, a.payload.size() - protocol::kGatheredHeaderBytes);
  for (std::size_t k = 0; k < std::size_t{rows} * channels; ++k) out.radiosity_lsb.push_back(r.u32());
  return true;
}

// One row in pieces, from its start; false when the budget shrank on the way (start again).
bool send_in_pieces(TargetLink& link, const QuantisedRows& q, std::uint32_t e, GatherResult& out) {
  for (std::uint16_t offset = 0; offset < q.patch_count;) {
    std::uint16_t count = 0;
    const std::vector<std::uint8_t> rec = record(q, e, offset, link.payload_budget() - protocol::kGatherHeaderBytes, &count);
    if (count == 0) throw LinkError("GATHER: the link's payload cannot hold one factor of a row");
    std::vector<std::uint8_t> payload = header(e, 1, offset, count);
    payload.insert(payload.end(), rec.begin(), rec.end());
    Answer a;
    try {
      a = link.request(MessageType::gather, payload, payload.size());
    } catch (const PayloadShrunk&) {
      return false;
    }
    const bool last = offset + count == q.patch_count;
    if (answer(a, e, 1, q.channel_count, out) != last)
      throw LinkError("GATHERED: the row's completion does not match its pieces");
    offset = static_cast<std::uint16_t>(offset + count);
  }
  return true;
}

}  // namespace

GatherResult gather_on_target(TargetLink& link, const QuantisedRows& q) {
  GatherResult out;
  out.radiosity_lsb.reserve(std::size_t{q.element_count} * q.channel_count);
  const std::uint16_t most = protocol::gathered_rows_per_payload(link.target().max_payload, q.channel_count);
  if (most == 0) throw LinkError("GATHER: the target's payload cannot hold one GATHERED row");
  for (std::uint32_t e = 0; e < q.element_count;) {
    const std::size_t budget = link.payload_budget();
    std::vector<std::uint8_t> body;
    std::uint16_t rows = 0;
    while (rows < most && e + rows < q.element_count) {
      std::uint16_t count = 0;
      const std::size_t room = budget - protocol::kGatherHeaderBytes - body.size();
      const std::vector<std::uint8_t> rec = record(q, e + rows, 0, room, &count);
      if (count != q.patch_count) break;  // not whole: it waits for the next frame, or goes in pieces
      body.insert(body.end(), rec.begin(), rec.end());
      ++rows;
    }
    if (rows == 0) {
      if (send_in_pieces(link, q, e, out)) ++e;
      continue;
    }
    std::vector<std::uint8_t> payload = header(e, rows, 0, q.patch_count);
    payload.insert(payload.end(), body.begin(), body.end());
    Answer a;
    try {
      a = link.request(MessageType::gather, payload, payload.size());
    } catch (const PayloadShrunk&) {
      continue;  // nothing is kept per row: build it again, smaller
    }
    if (!answer(a, e, rows, q.channel_count, out)) throw LinkError("GATHERED: whole rows answered as incomplete");
    e += rows;
  }
  return out;
}

}  // namespace radbake
