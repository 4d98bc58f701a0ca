#include "radbake/protocol/messages.h"

#include "radbake/protocol/wire.h"

namespace radbake::protocol {

const char* message_type_name(MessageType type) {
  switch (type) {
    case MessageType::hello: return "HELLO";
    case MessageType::begin_scene: return "BEGIN_SCENE";
    case MessageType::patches: return "PATCHES";
    case MessageType::column: return "COLUMN";
    case MessageType::solve: return "SOLVE";
    case MessageType::status: return "STATUS";
    case MessageType::read_result: return "READ_RESULT";
    case MessageType::gather: return "GATHER";
    case MessageType::hello_reply: return "HELLO_REPLY";
    case MessageType::ok: return "OK";
    case MessageType::error: return "ERROR";
    case MessageType::status_reply: return "STATUS_REPLY";
    case MessageType::result: return "RESULT";
    case MessageType::gathered: return "GATHERED";
  }
  return "unknown";
}

const char* error_code_name(ErrorCode code) {
  switch (code) {
    case ErrorCode::bad_cobs: return "malformed frame stuffing";
    case ErrorCode::too_long: return "frame too long";
    case ErrorCode::bad_crc: return "bad CRC";
    case ErrorCode::bad_length: return "bad length";
    case ErrorCode::unknown_type: return "unknown message type";
    case ErrorCode::wrong_session: return "wrong session (the target has restarted)";
    case ErrorCode::bad_version: return "unsupported protocol version";
    case ErrorCode::bad_state: return "not allowed in the target's state";
    case ErrorCode::out_of_range: return "index out of range";
    case ErrorCode::out_of_order: return "out of order";
    case ErrorCode::capacity: return "scene does not fit the target";
    case ErrorCode::bad_value: return "value out of range";
    case ErrorCode::bad_column: return "invalid form-factor column";
    case ErrorCode::solver: return "solver refused";
  }
  return "unknown error";
}

const char* target_state_name(TargetState state) {
  switch (state) {
    case TargetState::idle: return "idle";
    case TargetState::loading: return "loading";
    case TargetState::need_column: return "waiting for a column";
    case TargetState::solving: return "solving";
    case TargetState::done: return "done";
    case TargetState::failed: return "failed";
  }
  return "unknown";
}

size_t encode(const HelloReply& m, uint8_t* out, size_t capacity) {
  WireWriter w(out, capacity);
  w.u16(m.protocol_version);
  w.u8(m.firmware_major);
  w.u8(m.firmware_minor);
  w.u8(m.firmware_patch);
  w.u32(m.build_id);
  w.bytes(reinterpret_cast<const uint8_t*>(m.target_name), kTargetNameBytes);
  w.u32(m.arena_bytes);
  w.u8(m.max_channels);
  w.u16(m.max_payload);
  w.u8(static_cast<uint8_t>(m.link));
  w.u32(m.session);
  w.u8(m.window);
  return w.ok() ? w.size() : 0;
}

bool decode(const uint8_t* in, size_t size, HelloReply* m) {
  WireReader r(in, size);
  m->protocol_version = r.u16();
  m->firmware_major = r.u8();
  m->firmware_minor = r.u8();
  m->firmware_patch = r.u8();
  m->build_id = r.u32();
  const uint8_t* name = r.bytes(kTargetNameBytes);
  for (size_t k = 0; k < kTargetNameBytes; ++k) m->target_name[k] = name ? static_cast<char>(name[k]) : '\0';
  m->target_name[kTargetNameBytes - 1] = '\0';
  m->arena_bytes = r.u32();
  m->max_channels = r.u8();
  m->max_payload = r.u16();
  m->link = static_cast<LinkKind>(r.u8());
  m->session = r.u32();
  m->window = r.u8();
  return r.done();
}

size_t encode(const BeginScene& m, uint8_t* out, size_t capacity) {
  WireWriter w(out, capacity);
  w.u16(m.patch_count);
  w.u8(m.channel_count);
  w.u8(static_cast<uint8_t>(m.mode));
  return w.ok() ? w.size() : 0;
}

bool decode(const uint8_t* in, size_t size, BeginScene* m) {
  WireReader r(in, size);
  m->patch_count = r.u16();
  m->channel_count = r.u8();
  m->mode = static_cast<SolveMode>(r.u8());
  return r.done();
}

size_t encode(const SolveRequest& m, uint8_t* out, size_t capacity) {
  WireWriter w(out, capacity);
  w.u32(m.tolerance_q32);
  w.u32(m.max_shots);
  w.u8(m.flags);
  return w.ok() ? w.size() : 0;
}

bool decode(const uint8_t* in, size_t size, SolveRequest* m) {
  WireReader r(in, size);
  m->tolerance_q32 = r.u32();
  m->max_shots = r.u32();
  m->flags = r.u8();
  return r.done();
}

size_t encode(const ResultRequest& m, uint8_t* out, size_t capacity) {
  WireWriter w(out, capacity);
  w.u16(m.first);
  w.u16(m.count);
  return w.ok() ? w.size() : 0;
}

bool decode(const uint8_t* in, size_t size, ResultRequest* m) {
  WireReader r(in, size);
  m->first = r.u16();
  m->count = r.u16();
  return r.done();
}

size_t encode(const ErrorReply& m, uint8_t* out, size_t capacity) {
  WireWriter w(out, capacity);
  w.u8(static_cast<uint8_t>(m.code));
  w.u16(m.detail);
  w.u32(m.value);
  return w.ok() ? w.size() : 0;
}

bool decode(const uint8_t* in, size_t size, ErrorReply* m) {
  WireReader r(in, size);
  m->code = static_cast<ErrorCode>(r.u8());
  m->detail = r.u16();
  m->value = r.u32();
  return r.done();
}

size_t encode(const StatusReply& m, uint8_t* out, size_t capacity) {
  WireWriter w(out, capacity);
  w.u8(static_cast<uint8_t>(m.state));
  w.u16(m.shooter);
  w.u16(m.following);
  w.u16(m.shooter_received);
  w.u16(m.following_received);
  w.u32(m.shots);
  w.u64(m.emitted_power);
  w.u64(m.unshot_power);
  w.i64(m.residue_q16);
  w.u32(m.saturations);
  w.u8(m.stop);
  w.u8(m.solver_error);
  return w.ok() ? w.size() : 0;
}

bool decode(const uint8_t* in, size_t size, StatusReply* m) {
  WireReader r(in, size);
  m->state = static_cast<TargetState>(r.u8());
  m->shooter = r.u16();
  m->following = r.u16();
  m->shooter_received = r.u16();
  m->following_received = r.u16();
  m->shots = r.u32();
  m->emitted_power = r.u64();
  m->unshot_power = r.u64();
  m->residue_q16 = r.i64();
  m->saturations = r.u32();
  m->stop = r.u8();
  m->solver_error = r.u8();
  return r.done();
}

size_t encode_hello(uint16_t protocol_version, uint8_t* out, size_t capacity) {
  WireWriter w(out, capacity);
  w.u16(protocol_version);
  return w.ok() ? w.size() : 0;
}

bool decode_hello(const uint8_t* in, size_t size, uint16_t* protocol_version) {
  WireReader r(in, size);
  *protocol_version = r.u16();
  return r.done();
}

size_t encode(const PatchRun& m, uint8_t* out, size_t capacity) {
  WireWriter w(out, capacity);
  w.u16(m.first);
  w.u16(m.count);
  return w.ok() ? w.size() : 0;
}

bool decode(const uint8_t* in, size_t size, uint8_t channels, PatchRun* m) {
  WireReader r(in, size);
  m->first = r.u16();
  m->count = r.u16();
  return r.ok() && r.remaining() == static_cast<size_t>(m->count) * patch_record_bytes(channels);
}

size_t encode(const ColumnRun& m, uint8_t* out, size_t capacity) {
  if (m.shift >= kColumnZeroRuns) return 0;  // would read as the flag
  WireWriter w(out, capacity);
  w.u16(m.column);
  w.u8(static_cast<uint8_t>(m.shift | (m.zero_runs ? kColumnZeroRuns : 0u)));
  w.u16(m.offset);
  w.u16(m.count);
  return w.ok() ? w.size() : 0;
}

bool decode(const uint8_t* in, size_t size, ColumnRun* m, size_t* malformed_at) {
  WireReader r(in, size);
  m->column = r.u16();
  const uint8_t shift = r.u8();
  m->shift = static_cast<uint8_t>(shift & ~kColumnZeroRuns);
  m->zero_runs = (shift & kColumnZeroRuns) != 0;
  m->offset = r.u16();
  m->count = r.u16();
  size_t bad = kColumnRunHeaderBytes;
  bool ok = r.ok();
  if (ok && !m->zero_runs) {
    ok = r.remaining() == static_cast<size_t>(m->count) * 2u;
  } else if (ok) {
    ZeroRunReader records(in + kColumnRunHeaderBytes, r.remaining(), m->count);
    ZeroRunRecord record{};
    while (records.next(&record)) {
    }
    ok = records.complete();
    bad += records.record_offset();
  }
  if (!ok && malformed_at != nullptr) *malformed_at = r.ok() ? bad : 0;
  return ok;
}

bool ZeroRunReader::next(ZeroRunRecord* record) {
  if (!ok_ || at_ == size_) return false;
  const size_t left = size_ - at_;
  const uint8_t zeros = left >= kZeroRunRecordHeaderBytes ? body_[at_] : 0;
  const uint8_t literals = left >= kZeroRunRecordHeaderBytes ? body_[at_ + 1] : 0;
  // Short of a header, empty, past the count, or short of its literals: malformed, and at_ stays
  // at the record's start so the caller can say where.
  if (left < kZeroRunRecordHeaderBytes || (zeros == 0 && literals == 0) || entries_ + zeros + literals > count_ ||
      left - kZeroRunRecordHeaderBytes < 2u * literals) {
    ok_ = false;
    return false;
  }
  *record = ZeroRunRecord{zeros, literals, body_ + at_ + kZeroRunRecordHeaderBytes};
  at_ += kZeroRunRecordHeaderBytes + 2u * literals;
  entries_ += static_cast<uint32_t>(zeros) + literals;
  return true;
}

size_t encode_zero_runs(const uint16_t* mantissas, uint16_t available, uint8_t* out, size_t capacity, uint16_t* covered) {
  size_t at = 0;
  uint32_t k = 0;
  while (k < available && capacity - at >= kZeroRunRecordHeaderBytes) {
    uint32_t zeros = 0;
    while (k + zeros < available && zeros < kZeroRunMax && mantissas[k + zeros] == 0) ++zeros;
    const size_t room = (capacity - at - kZeroRunRecordHeaderBytes) / 2u;
    const uint32_t most = room < kZeroRunMax ? static_cast<uint32_t>(room) : kZeroRunMax;
    uint32_t literals = 0;
    while (k + zeros + literals < available && literals < most && mantissas[k + zeros + literals] != 0) ++literals;
    if (zeros == 0 && literals == 0) break;  // a literal is next and there is no room for it
    out[at] = static_cast<uint8_t>(zeros);
    out[at + 1] = static_cast<uint8_t>(literals);
    WireWriter w(out + at + kZeroRunRecordHeaderBytes, 2u * literals);
    for (uint32_t l = 0; l < literals; ++l) w.u16(mantissas[k + zeros + l]);
    at += kZeroRunRecordHeaderBytes + 2u * literals;
    k += zeros + literals;
  }
  *covered = static_cast<uint16_t>(k);
  return at;
}

size_t encode(const ResultRun& m, uint8_t* out, size_t capacity) {
  WireWriter w(out, capacity);
  w.u16(m.first);
  w.u16(m.count);
  w.u8(m.channels);
  return w.ok() ? w.size() : 0;
}

bool decode(const uint8_t* in, size_t size, ResultRun* m) {
  WireReader r(in, size);
  m->first = r.u16();
  m->count = r.u16();
  m->channels = r.u8();
  return r.ok() && r.remaining() == static_cast<size_t>(m->count) * 4u * m->channels;
}

}  // namespace radbake::protocol
