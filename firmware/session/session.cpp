#include "session/session.h"

#include "radbake/protocol/wire.h"

namespace radbake::fw {
namespace {

using protocol::ErrorCode;
using protocol::FrameHeader;
using protocol::MessageType;
using protocol::SolveMode;
using protocol::TargetState;

constexpr size_t align4(size_t bytes) { return (bytes + 3u) & ~static_cast<size_t>(3u); }

// Frames an answer and sends it. Sequenced answers are kept for a retransmitted request;
// refusals (unsequenced) go through their own small buffer so that cache survives them.
void send(Session& s, MessageType type, uint16_t sequence, uint8_t flags, const uint8_t* payload, size_t length) {
  const FrameHeader header{static_cast<uint8_t>(type), flags, sequence, s.identity.session, static_cast<uint16_t>(length)};
  const bool refusal = (flags & protocol::kFlagUnsequenced) != 0;
  uint8_t* out = refusal ? s.refusal : s.memory.answer;
  const size_t capacity = refusal ? sizeof s.refusal : protocol::frame_wire_bytes(s.memory.max_payload);
  const size_t n = protocol::encode_frame(header, payload, s.memory.scratch, s.memory.max_payload + protocol::kFrameOverhead, out,
                                          capacity);
  if (n == 0) return;  // cannot happen: every answer is sized below max_payload
  if (!refusal) {
    s.answer_bytes = n;
    s.answered = true;
    s.last_sequence = sequence;
  }
  s.link.write(s.link.context, out, n);
}

void send_error(Session& s, uint16_t sequence, ErrorCode code, uint16_t detail = 0, uint32_t value = 0, uint8_t flags = 0) {
  const protocol::ErrorReply e{code, detail, value};
  const size_t n = protocol::encode(e, s.payload, sizeof s.payload);
  send(s, MessageType::error, sequence, flags, s.payload, n);
}

void send_ok(Session& s, uint16_t sequence) { send(s, MessageType::ok, sequence, 0, nullptr, 0); }

void send_status(Session& s, uint16_t sequence) {
  const SolveReport& r = s.solver.report;
  const bool streaming = s.mode == SolveMode::streaming;
  const Session::Slot& next = s.slots[s.next_slot];
  const Session::Slot& following = s.slots[s.next_slot ^ 1u];
  const protocol::StatusReply m{s.state,
                                s.solver.next_shooter,
                                streaming ? following.column : kNoColumn,
                                streaming ? next.received : s.patch_count,
                                streaming ? following.received : s.patch_count,
                                r.shots,
                                r.emitted_power,
                                r.unshot_power,
                                r.residue_q16,
                                r.saturations,
                                static_cast<uint8_t>(r.stop),
                                static_cast<uint8_t>(r.error)};
  const size_t n = protocol::encode(m, s.payload, sizeof s.payload);
  send(s, MessageType::status_reply, sequence, 0, s.payload, n);
}

void send_hello(Session& s, uint16_t sequence) {
  protocol::HelloReply m{};
  m.protocol_version = protocol::kProtocolVersion;
  m.firmware_major = s.identity.firmware_major;
  m.firmware_minor = s.identity.firmware_minor;
  m.firmware_patch = s.identity.firmware_patch;
  m.build_id = s.identity.build_id;
  for (size_t k = 0; k + 1 < protocol::kTargetNameBytes && s.identity.target_name[k] != '\0'; ++k)
    m.target_name[k] = s.identity.target_name[k];
  m.arena_bytes = static_cast<uint32_t>(s.memory.arena_bytes);
  m.max_channels = kMaxChannels;
  m.max_payload = s.memory.max_payload;
  m.link = s.identity.link;
  m.session = s.identity.session;
  m.window = s.memory.window < 1 ? 1 : (s.memory.window > protocol::kMaxWindow ? protocol::kMaxWindow : s.memory.window);
  const size_t n = protocol::encode(m, s.payload, sizeof s.payload);
  send(s, MessageType::hello_reply, sequence, 0, s.payload, n);
}

// Bytes the scene needs beyond the solver's arrays.
size_t matrix_bytes(SolveMode mode, size_t n) {
  return mode == SolveMode::resident ? align4(n * n * 2) + align4(n) : 2 * align4(n * 2);
}

void on_begin_scene(Session& s, const protocol::Frame& f) {
  protocol::BeginScene m{};
  if (!protocol::decode(f.payload, f.header.length, &m)) return send_error(s, f.header.sequence, ErrorCode::bad_length);
  if (m.mode != SolveMode::resident && m.mode != SolveMode::streaming)
    return send_error(s, f.header.sequence, ErrorCode::bad_value, 2);
  const size_t solver_bytes = solver_arena_bytes(m.patch_count, m.channel_count);
  if (solver_bytes == 0) return send_error(s, f.header.sequence, ErrorCode::bad_value, m.patch_count == 0 ? 0 : 1);
  const size_t needed = session_arena_bytes(m.mode, m.patch_count, m.channel_count);
  if (needed > s.memory.arena_bytes)
    return send_error(s, f.header.sequence, ErrorCode::capacity, 0, static_cast<uint32_t>(s.memory.arena_bytes));
  const SolverError e = solver_init(s.solver, s.memory.arena, solver_bytes, m.patch_count, m.channel_count);
  if (e != SolverError::none) return send_error(s, f.header.sequence, ErrorCode::solver, static_cast<uint16_t>(e));
  s.mode = m.mode;
  s.patch_count = m.patch_count;
  s.channel_count = m.channel_count;
  s.patches_loaded = 0;
  s.columns_loaded = 0;
  s.column_offset = 0;
  s.mantissas = static_cast<uint16_t*>(static_cast<void*>(s.memory.arena + solver_bytes));  // 4-aligned offset
  s.shifts = m.mode == SolveMode::resident ? s.memory.arena + solver_bytes + align4(size_t{m.patch_count} * m.patch_count * 2)
                                           : nullptr;
  s.state = TargetState::loading;
  send_ok(s, f.header.sequence);
}

void on_patches(Session& s, const protocol::Frame& f) {
  if (s.state == TargetState::idle || s.state == TargetState::need_column || s.state == TargetState::solving)
    return send_error(s, f.header.sequence, ErrorCode::bad_state, 0, static_cast<uint32_t>(s.state));
  protocol::PatchRun run{};
  if (!protocol::decode(f.payload, f.header.length, s.channel_count, &run))
    return send_error(s, f.header.sequence, ErrorCode::bad_length);
  // New materials start again at patch 0; otherwise the run continues where the last one ended.
  if (run.first != 0 && run.first != s.patches_loaded)
    return send_error(s, f.header.sequence, ErrorCode::out_of_order, run.first, s.patches_loaded);
  if (run.count == 0 || run.count > s.patch_count - run.first)
    return send_error(s, f.header.sequence, ErrorCode::out_of_range, run.first);
  protocol::WireReader r(f.payload + 4, f.header.length - 4u);
  for (uint16_t k = 0; k < run.count; ++k) {
    uint16_t rho[kMaxChannels];
    uint32_t emission[kMaxChannels];
    const uint32_t area = r.u32();
    for (uint8_t c = 0; c < s.channel_count; ++c) rho[c] = r.u16();
    for (uint8_t c = 0; c < s.channel_count; ++c) emission[c] = r.u32();
    const SolverError e = solver_set_patch(s.solver, static_cast<uint16_t>(run.first + k), area, rho, emission);
    if (e != SolverError::none) {
      s.patches_loaded = static_cast<uint16_t>(run.first + k);  // the good ones before it stay
      return send_error(s, f.header.sequence, ErrorCode::solver, static_cast<uint16_t>(e), run.first + k);
    }
  }
  s.patches_loaded = static_cast<uint16_t>(run.first + run.count);
  s.state = TargetState::loading;
  send_ok(s, f.header.sequence);
}

// Expands a run into `column` at the run's offset, dense or zero runs (decode has checked that
// its records cover exactly count entries), checking every factor ≤ 1. Its first `skip` entries
// (those the column already holds: a run overlapping them, in the window) are checked, not
// written, so held entries never change. A refused run may leave entries past the column's
// received ones written, which nothing reads before they are sent again.
bool store_run(const protocol::ColumnRun& run, const uint8_t* body, size_t body_bytes, uint16_t* column, uint32_t skip = 0) {
  const uint32_t one = run.shift >= 16 ? 0xFFFFu : 1u << run.shift;
  uint16_t* out = column + run.offset;
  if (!run.zero_runs) {
    for (uint16_t k = 0; k < run.count; ++k) {
      const uint16_t m = protocol::load_u16(body + 2u * k);
      if (m > one) return false;
      if (k >= skip) out[k] = m;
    }
    return true;
  }
  protocol::ZeroRunReader records(body, body_bytes, run.count);
  protocol::ZeroRunRecord record{};
  uint32_t k = 0;
  while (records.next(&record)) {  // at most count entries in all, the reader's guarantee
    for (uint8_t z = 0; z < record.zeros; ++z, ++k)
      if (k >= skip) out[k] = 0;
    for (uint8_t l = 0; l < record.literal_count; ++l, ++k) {
      const uint16_t m = protocol::load_u16(record.literals + 2u * l);
      if (m > one) return false;
      if (k >= skip) out[k] = m;
    }
  }
  return records.complete();
}

const uint8_t* run_body(const protocol::Frame& f) { return f.payload + protocol::kColumnRunHeaderBytes; }
size_t run_body_bytes(const protocol::Frame& f) { return f.header.length - protocol::kColumnRunHeaderBytes; }

uint16_t* slot_data(Session& s, uint8_t slot) {
  return s.mantissas + static_cast<size_t>(slot) * align4(size_t{s.patch_count} * 2) / 2;
}

// Resident: columns arrive in order, each in runs in order, any time before SOLVE.
void on_resident_column(Session& s, const protocol::Frame& f, const protocol::ColumnRun& run) {
  if (s.state != TargetState::loading && s.state != TargetState::done)
    return send_error(s, f.header.sequence, ErrorCode::bad_state, 0, static_cast<uint32_t>(s.state));
  if (run.column != s.columns_loaded)
    return send_error(s, f.header.sequence, ErrorCode::out_of_order, run.column, s.columns_loaded);
  if (run.offset != s.column_offset)
    return send_error(s, f.header.sequence, ErrorCode::out_of_order, run.offset, s.column_offset);
  if (run.offset != 0 && run.shift != s.column_shift) return send_error(s, f.header.sequence, ErrorCode::bad_column, run.column);
  if (!store_run(run, run_body(f), run_body_bytes(f), s.mantissas + size_t{run.column} * s.patch_count))
    return send_error(s, f.header.sequence, ErrorCode::bad_column, run.column);
  s.column_shift = run.shift;
  s.column_offset = static_cast<uint16_t>(run.offset + run.count);
  if (s.column_offset == s.patch_count) {
    s.column_offset = 0;
    s.shifts[run.column] = run.shift;
    ++s.columns_loaded;
  }
  send_ok(s, f.header.sequence);
}

// Streaming: the next shooter's column or the one after it, each in runs in order. Answered with
// STATUS, whose counts acknowledge what the target holds (the window, protocol/messages.h): a run
// that starts at or before them is stored past them, one that cannot be used now is answered and
// not stored. Once the next column is complete the shot is pending and session_poll takes it.
void on_streaming_column(Session& s, const protocol::Frame& f, const protocol::ColumnRun& run) {
  // A column sent ahead of need can cross the shot that ends the solve: not an error, and nothing
  // to store; the STATUS says it is done.
  if (s.state == TargetState::done) return send_status(s, f.header.sequence);
  if (s.state != TargetState::need_column && s.state != TargetState::solving)
    return send_error(s, f.header.sequence, ErrorCode::bad_state, 0, static_cast<uint32_t>(s.state));
  uint8_t slot = 2;
  for (uint8_t k = 0; k < 2; ++k)
    if (s.slots[k].column == run.column) slot = k;
  // A column not scheduled (in flight across the shot that took it, or ahead of a change of
  // shooter), or a run past what the column holds (one before it was lost): STATUS says where to go on.
  if (slot == 2) return send_status(s, f.header.sequence);
  Session::Slot& target = s.slots[slot];
  if (run.offset > target.received) return send_status(s, f.header.sequence);
  if (target.received > 0 && run.shift != target.shift)
    return send_error(s, f.header.sequence, ErrorCode::bad_column, run.column);
  if (!store_run(run, run_body(f), run_body_bytes(f), slot_data(s, slot), target.received - run.offset))
    return send_error(s, f.header.sequence, ErrorCode::bad_column, run.column);
  target.shift = run.shift;
  const uint16_t end = static_cast<uint16_t>(run.offset + run.count);  // on_column checked: at most patch_count
  if (end > target.received) target.received = end;
  if (slot == s.next_slot && target.received == s.patch_count) s.state = TargetState::solving;
  send_status(s, f.header.sequence);
}

void on_column(Session& s, const protocol::Frame& f) {
  protocol::ColumnRun run{};
  size_t malformed_at = 0;  // detail: where in the payload it stops making sense
  if (!protocol::decode(f.payload, f.header.length, &run, &malformed_at))
    return send_error(s, f.header.sequence, ErrorCode::bad_length, static_cast<uint16_t>(malformed_at));
  if (s.state == TargetState::idle) return send_error(s, f.header.sequence, ErrorCode::bad_state, 0, 0);
  if (run.column >= s.patch_count) return send_error(s, f.header.sequence, ErrorCode::out_of_range, run.column);
  if (run.count == 0 || run.count > s.patch_count - run.offset || run.offset >= s.patch_count)
    return send_error(s, f.header.sequence, ErrorCode::out_of_range, run.offset);
  if (run.shift > kColumnShiftMax) return send_error(s, f.header.sequence, ErrorCode::bad_column, run.column);
  if (s.mode == SolveMode::streaming) return on_streaming_column(s, f, run);
  on_resident_column(s, f, run);
}

// Streaming slots after SOLVE or a shot: the next shooter's column in one, the following one's
// (with lookahead) in the other. A slot already holding the right column keeps what it has.
void assign_slots(Session& s) {
  const uint16_t next = s.solver.next_shooter;
  const uint16_t following = s.solver.lookahead ? s.solver.following_shooter : kNoColumn;
  uint8_t keep = 2;
  for (uint8_t k = 0; k < 2; ++k)
    if (s.slots[k].column == next) keep = k;
  // A new next column goes into the slot that does not hold the following one.
  s.next_slot = keep != 2 ? keep : (s.slots[0].column == following ? 1 : 0);
  Session::Slot& other = s.slots[s.next_slot ^ 1u];
  if (keep == 2) s.slots[s.next_slot] = Session::Slot{next, 0, 0};
  if (other.column != following) other = Session::Slot{following, 0, 0};
  s.state = s.slots[s.next_slot].received == s.patch_count ? TargetState::solving : TargetState::need_column;
}

void on_solve(Session& s, const protocol::Frame& f) {
  protocol::SolveRequest m{};
  if (!protocol::decode(f.payload, f.header.length, &m)) return send_error(s, f.header.sequence, ErrorCode::bad_length);
  if (s.state == TargetState::idle || s.patches_loaded != s.patch_count ||
      (s.mode == SolveMode::resident && s.columns_loaded != s.patch_count))
    return send_error(s, f.header.sequence, ErrorCode::bad_state, 0, static_cast<uint32_t>(s.state));
  if ((m.flags & ~protocol::kSolveLookahead) != 0) return send_error(s, f.header.sequence, ErrorCode::bad_value, m.flags);
  const SolverError e = solver_start(s.solver, (m.flags & protocol::kSolveLookahead) != 0);
  if (e != SolverError::none) return send_error(s, f.header.sequence, ErrorCode::solver, static_cast<uint16_t>(e));
  s.limits = SolveLimits{m.tolerance_q32, m.max_shots};
  s.slots[0] = s.slots[1] = Session::Slot{kNoColumn, 0, 0};
  if (solver_done(s.solver, s.limits)) s.state = TargetState::done;
  else if (s.mode == SolveMode::streaming) assign_slots(s);
  else s.state = TargetState::solving;
  send_status(s, f.header.sequence);
}

void on_read_result(Session& s, const protocol::Frame& f) {
  protocol::ResultRequest m{};
  if (!protocol::decode(f.payload, f.header.length, &m)) return send_error(s, f.header.sequence, ErrorCode::bad_length);
  if (s.state == TargetState::idle || s.state == TargetState::loading)
    return send_error(s, f.header.sequence, ErrorCode::bad_state, 0, static_cast<uint32_t>(s.state));
  const uint16_t most = protocol::results_per_payload(s.memory.max_payload, s.channel_count);
  if (m.count == 0 || m.count > most || m.first >= s.patch_count || m.count > s.patch_count - m.first)
    return send_error(s, f.header.sequence, ErrorCode::out_of_range, m.first, most);
  // Built straight into the scratch area's payload slot would alias; use the receive buffer,
  // which holds nothing we still need once the request is decoded.
  uint8_t* out = s.memory.receive;
  protocol::WireWriter w(out, s.memory.max_payload);
  w.u16(m.first);
  w.u16(m.count);
  w.u8(s.channel_count);
  for (uint32_t k = 0; k < m.count; ++k)
    for (uint8_t c = 0; c < s.channel_count; ++c) w.u32(solver_radiosity(s.solver, static_cast<uint16_t>(m.first + k), c));
  send(s, MessageType::result, f.header.sequence, 0, out, w.size());
}

// ---- GATHER (protocol/gather.h): element rows in, element radiosities out, nothing kept per element.

// Feeds a record's body (count entries from offset) to the accumulator in chunks, dense or zero runs.
GatherError gather_body(Session& s, const protocol::GatherRecord& rec, uint16_t offset, uint16_t count) {
  const GatherSource source = gather_source(s.solver);
  constexpr uint16_t kChunk = 32;
  uint16_t chunk[kChunk];
  uint16_t filled = 0;
  uint16_t at = offset;
  const auto flush = [&]() {
    const GatherError e = gather_add(s.gather, source, at, chunk, filled);
    at = static_cast<uint16_t>(at + filled);
    filled = 0;
    return e;
  };
  const auto put = [&](uint16_t m) {
    chunk[filled++] = m;
    return filled == kChunk ? flush() : GatherError::none;
  };
  if (!rec.zero_runs) {
    if (rec.body_bytes != 2u * count) return GatherError::bad_row;
    for (uint16_t k = 0; k < count; ++k)
      if (const GatherError e = put(protocol::load_u16(rec.body + 2u * k)); e != GatherError::none) return e;
    return flush();
  }
  protocol::ZeroRunReader records(rec.body, rec.body_bytes, count);
  protocol::ZeroRunRecord record{};
  while (records.next(&record)) {  // at most count entries in all, the reader's guarantee
    for (uint8_t z = 0; z < record.zeros; ++z)
      if (const GatherError e = put(0); e != GatherError::none) return e;
    for (uint8_t l = 0; l < record.literal_count; ++l)
      if (const GatherError e = put(protocol::load_u16(record.literals + 2u * l)); e != GatherError::none) return e;
  }
  if (!records.complete()) return GatherError::bad_row;
  return flush();
}

ErrorCode gather_error_code(GatherError e) {
  return e == GatherError::out_of_order ? ErrorCode::out_of_order : ErrorCode::bad_column;
}

void on_gather(Session& s, const protocol::Frame& f) {
  const uint16_t seq = f.header.sequence;
  if (s.state != TargetState::done) return send_error(s, seq, ErrorCode::bad_state, 0, static_cast<uint32_t>(s.state));
  protocol::GatherReader reader(f.payload, f.header.length, s.channel_count);
  protocol::GatherHeader h{};
  if (!reader.header(&h)) return send_error(s, seq, ErrorCode::bad_length);
  const uint16_t n = s.patch_count;
  const uint16_t most = protocol::gathered_rows_per_payload(s.memory.max_payload, s.channel_count);
  if (h.rows == 0 || h.rows > most || h.first > 0xFFFFFFFFu - h.rows)
    return send_error(s, seq, ErrorCode::out_of_range, h.rows, most);
  if (h.count == 0 || h.offset >= n || h.count > n - h.offset) return send_error(s, seq, ErrorCode::out_of_range, h.offset);
  if (h.rows > 1 && (h.offset != 0 || h.count != n)) return send_error(s, seq, ErrorCode::bad_value, 1);
  protocol::WireWriter w(s.payload, sizeof s.payload);
  const protocol::GatheredHeader placeholder{h.first, h.rows, 0, s.channel_count, 0};
  uint8_t head[protocol::kGatheredHeaderBytes];
  protocol::encode(placeholder, head, sizeof head);
  w.bytes(head, sizeof head);  // rewritten below with the outcome
  uint32_t saturations = 0;
  bool complete = false;
  for (uint16_t k = 0; k < h.rows; ++k) {
    protocol::GatherRecord rec{};
    if (!reader.next(&rec)) return send_error(s, seq, ErrorCode::bad_length, k);
    if (rec.shift > kColumnShiftMax) return send_error(s, seq, ErrorCode::bad_column, k);
    const uint32_t element = h.first + k;
    if (h.offset == 0) {  // a row (again) from its start
      gather_begin(s.gather, rec.shift);
      s.gather_element = element;
      s.gather_open = true;
    } else if (!s.gather_open || element != s.gather_element || rec.shift != s.gather.shift || h.offset != s.gather.received) {
      return send_error(s, seq, ErrorCode::out_of_order, h.offset, s.gather_open ? s.gather.received : 0);
    }
    if (const GatherError e = gather_body(s, rec, h.offset, h.count); e != GatherError::none) {
      s.gather_open = false;
      return send_error(s, seq, gather_error_code(e), k);
    }
    complete = s.gather.received == n;
    if (!complete) continue;  // one row in pieces: the next piece continues it
    uint32_t radiosity[kMaxChannels];
    if (const GatherError e = gather_finish(s.gather, gather_source(s.solver), rec.reflectance, rec.emission, radiosity,
                                            &saturations);
        e != GatherError::none)
      return send_error(s, seq, gather_error_code(e), k);
    s.gather_open = false;
    for (uint8_t c = 0; c < s.channel_count; ++c) w.u32(radiosity[c]);
  }
  if (!reader.done()) return send_error(s, seq, ErrorCode::bad_length, h.rows);
  const protocol::GatheredHeader out{h.first, h.rows, static_cast<uint8_t>(complete ? 1 : 0), s.channel_count, saturations};
  protocol::encode(out, s.payload, sizeof s.payload);
  send(s, MessageType::gathered, seq, 0, s.payload, complete ? w.size() : protocol::kGatheredHeaderBytes);
}

void on_hello(Session& s, const protocol::Frame& f) {
  uint16_t version = 0;
  if (!protocol::decode_hello(f.payload, f.header.length, &version))
    return send_error(s, f.header.sequence, ErrorCode::bad_length);
  if (version != protocol::kProtocolVersion)
    return send_error(s, f.header.sequence, ErrorCode::bad_version, version, protocol::kProtocolVersion);
  send_hello(s, f.header.sequence);
}

void on_frame(Session& s, const protocol::Frame& f) {
  const FrameHeader& h = f.header;
  const auto type = static_cast<MessageType>(h.type);
  if (type != MessageType::hello && h.session != s.identity.session)
    return send_error(s, h.sequence, ErrorCode::wrong_session, 0, s.identity.session);
  if (s.answered && h.sequence == s.last_sequence) {  // a retransmission: answer again, act once
    s.link.write(s.link.context, s.memory.answer, s.answer_bytes);
    return;
  }
  switch (type) {
    case MessageType::hello: return on_hello(s, f);
    case MessageType::begin_scene: return on_begin_scene(s, f);
    case MessageType::patches: return on_patches(s, f);
    case MessageType::column: return on_column(s, f);
    case MessageType::solve: return on_solve(s, f);
    case MessageType::status: return send_status(s, h.sequence);
    case MessageType::read_result: return on_read_result(s, f);
    case MessageType::gather: return on_gather(s, f);
    default: return send_error(s, h.sequence, ErrorCode::unknown_type, h.type);
  }
}

ErrorCode refusal_code(protocol::DecodeStatus status) {
  switch (status) {
    case protocol::DecodeStatus::bad_cobs: return ErrorCode::bad_cobs;
    case protocol::DecodeStatus::too_long: return ErrorCode::too_long;
    case protocol::DecodeStatus::bad_crc: return ErrorCode::bad_crc;
    default: return ErrorCode::bad_length;
  }
}

}  // namespace

size_t session_arena_bytes(SolveMode mode, uint16_t patch_count, uint8_t channel_count) {
  const size_t solver_bytes = solver_arena_bytes(patch_count, channel_count);
  return solver_bytes == 0 ? 0 : solver_bytes + matrix_bytes(mode, patch_count);
}

void session_init(Session& s, const SessionIdentity& identity, const SessionMemory& memory, LinkWriter link) {
  s = Session{};
  s.identity = identity;
  s.memory = memory;
  s.link = link;
  s.decoder = protocol::FrameDecoder(memory.receive, protocol::frame_wire_bytes(memory.max_payload));
  s.state = TargetState::idle;
}

void session_receive(Session& s, const uint8_t* bytes, size_t length) {
  for (size_t k = 0; k < length; ++k) {
    const protocol::DecodeStatus status = s.decoder.feed(bytes[k]);
    if (status == protocol::DecodeStatus::none) continue;
    if (status == protocol::DecodeStatus::frame) {
      on_frame(s, s.decoder.frame());
      continue;
    }
    // Refused: answered, unsequenced, so the host retransmits what it last sent.
    FrameHeader h{};
    const uint16_t sequence = s.decoder.refused_header(&h) ? h.sequence : 0;
    send_error(s, sequence, refusal_code(status), 0, 0, protocol::kFlagUnsequenced);
  }
}

void session_switch_link(Session& s, protocol::LinkKind link) {
  if (link == s.identity.link) return;
  s.identity.link = link;
  s.answered = false;
  s.decoder = protocol::FrameDecoder(s.memory.receive, protocol::frame_wire_bytes(s.memory.max_payload));
}

bool session_poll(Session& s, uint32_t shot_budget) {
  if (s.state != TargetState::solving) return false;
  const bool streaming = s.mode == SolveMode::streaming;
  for (uint32_t k = 0; k < shot_budget && s.state == TargetState::solving; ++k) {
    if (solver_done(s.solver, s.limits)) {
      s.state = TargetState::done;
      break;
    }
    const uint16_t i = s.solver.next_shooter;
    const FormFactorColumn column = streaming ? FormFactorColumn{slot_data(s, s.next_slot), s.slots[s.next_slot].shift}
                                              : FormFactorColumn{s.mantissas + size_t{i} * s.patch_count, s.shifts[i]};
    if (solver_shoot(s.solver, column) != SolverError::none) {
      s.state = TargetState::failed;
      break;
    }
    if (solver_done(s.solver, s.limits)) s.state = TargetState::done;
    else if (streaming) assign_slots(s);
  }
  return s.state == TargetState::solving;
}

}  // namespace radbake::fw
