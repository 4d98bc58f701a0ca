#include "radbake/protocol/gather.h"

#include "radbake/protocol/messages.h"
#include "radbake/protocol/wire.h"

namespace radbake::protocol {

bool GatherReader::header(GatherHeader* h) {
  WireReader r(data_, size_);
  h->first = r.u32();
  h->rows = r.u16();
  h->offset = r.u16();
  h->count = r.u16();
  at_ = kGatherHeaderBytes;
  ok_ = r.ok() && channels_ >= 1 && channels_ <= 3;
  return ok_;
}

bool GatherReader::next(GatherRecord* rec) {
  if (!ok_ || at_ >= size_) return false;
  WireReader r(data_ + at_, size_ - at_);
  const uint8_t shift = r.u8();
  rec->shift = static_cast<uint8_t>(shift & ~kColumnZeroRuns);
  rec->zero_runs = (shift & kColumnZeroRuns) != 0;
  for (uint8_t c = 0; c < channels_; ++c) rec->reflectance[c] = r.u16();
  for (uint8_t c = 0; c < channels_; ++c) rec->emission[c] = r.u32();
  rec->body_bytes = r.u16();
  rec->body = r.bytes(rec->body_bytes);
  if (!r.ok()) {
    ok_ = false;
    return false;
  }
  at_ += gather_record_header_bytes(channels_) + rec->body_bytes;
  return true;
}

size_t encode(const GatherHeader& m, uint8_t* out, size_t capacity) {
  WireWriter w(out, capacity);
  w.u32(m.first);
  w.u16(m.rows);
  w.u16(m.offset);
  w.u16(m.count);
  return w.ok() ? w.size() : 0;
}

size_t encode(const GatheredHeader& m, uint8_t* out, size_t capacity) {
  WireWriter w(out, capacity);
  w.u32(m.first);
  w.u16(m.rows);
  w.u8(m.complete);
  w.u8(m.channels);
  w.u32(m.saturations);
  return w.ok() ? w.size() : 0;
}

bool decode(const uint8_t* in, size_t size, GatheredHeader* m) {
  WireReader r(in, size);
  m->first = r.u32();
  m->rows = r.u16();
  m->complete = r.u8();
  m->channels = r.u8();
  m->saturations = r.u32();
  if (!r.ok() || m->channels < 1 || m->channels > 3 || m->complete > 1) return false;
  const size_t values = m->complete ? size_t{m->rows} * m->channels * 4u : 0u;
  return r.remaining() == values;
}

}  // namespace radbake::protocol
