// The session's messages: one definition for the host's encoder and the firmware's decoder.
//
// The host asks, the target answers; every answer echoes the request's sequence number, so an
// answer is also the acknowledgement, and a repeated sequence number is a retransmission (the
// target answers it again from its cache without acting twice).
//
//   HELLO          → HELLO_REPLY   versions, build, name, capacity, frame size, link, session id,
//                                  window
//   BEGIN_SCENE    → OK            patch count, channels, resident or streaming
//   PATCHES        → OK            a run of patches in order: area, reflectance, emission
//   COLUMN         → OK | STATUS   a run of one column's mantissas in order, dense or with its
//                                  zeros as counts. Resident (OK): any time before SOLVE, columns
//                                  in order. Streaming (STATUS): the next shooter's column, or with
//                                  lookahead the following one's. Several runs may be in flight
//                                  (the window): each is answered with STATUS, whose counts are
//                                  a cumulative acknowledgement (see "The window" below)
//   SOLVE          → STATUS        start (or restart after new PATCHES) with tolerance and shot limit
//   STATUS         → STATUS        progress: state, shooter wanted, shots, powers, saturations
//   READ_RESULT    → RESULT        a run of radiosity values
//   GATHER         → GATHERED      after a solve, element rows to the patches: the elements'
//                                  radiosities back (protocol/gather.h)
//   anything bad   → ERROR         code and detail; nothing was acted on
#pragma once

#include <stddef.h>
#include <stdint.h>

namespace radbake::protocol {

// 2: COLUMN runs may carry their zeros as counts (kColumnZeroRuns).
// 3: HELLO_REPLY says the board's window; streaming COLUMN runs it cannot use now are answered
//    with STATUS, not refused (the window below); GATHER / GATHERED (the final gather of a
//    two-level solve, protocol/gather.h).
inline constexpr uint16_t kProtocolVersion = 3;
inline constexpr size_t kTargetNameBytes = 16;
inline constexpr uint16_t kNoPatch = 0xFFFF;  // "none" where a patch index is expected

enum class MessageType : uint8_t {
  hello = 0x01,
  begin_scene = 0x02,
  patches = 0x03,
  column = 0x04,
  solve = 0x05,
  status = 0x06,
  read_result = 0x07,
  gather = 0x08,
  hello_reply = 0x81,
  ok = 0x82,
  error = 0x83,
  status_reply = 0x84,
  result = 0x85,
  gathered = 0x86,
};

// The protocol's name for a type, as this header's comments and the host's messages spell it:
// "HELLO", "BEGIN_SCENE", "STATUS_REPLY"; "unknown" for a value that is none of them.
const char* message_type_name(MessageType type);

enum class LinkKind : uint8_t { byte_stream = 1, uart = 2, usb_bulk = 3, usb_hid = 4 };
enum class SolveMode : uint8_t { resident = 1, streaming = 2 };

enum class ErrorCode : uint8_t {
  bad_cobs = 1,
  too_long,
  bad_crc,
  bad_length,  // the payload's size is wrong for its type (COLUMN: detail, the offset where it goes wrong)
  unknown_type,
  wrong_session,  // detail: none; `value` carries the target's session (it reset)
  bad_version,    // value: the target's protocol version
  bad_state,      // not now: value carries the target's state
  out_of_range,   // detail: the offending index
  out_of_order,   // value: the index or offset expected next
  capacity,       // the scene does not fit; value: the arena bytes available
  bad_value,      // a field outside its range
  bad_column,     // a factor above 1 or a shift out of range
  solver,         // the solver refused; detail: its SolverError
};

const char* error_code_name(ErrorCode code);

enum class TargetState : uint8_t { idle = 0, loading, need_column, solving, done, failed };

const char* target_state_name(TargetState state);

struct HelloReply {
  uint16_t protocol_version;
  uint8_t firmware_major, firmware_minor, firmware_patch;
  uint32_t build_id;
  char target_name[kTargetNameBytes];  // NUL-padded
  uint32_t arena_bytes;                // memory for patches (and, resident, the matrix)
  uint8_t max_channels;
  uint16_t max_payload;  // the largest payload the target accepts in one frame
  LinkKind link;
  uint32_t session;
  uint8_t window;  // streaming COLUMN requests the board's link holds in flight without loss (1..kMaxWindow)
};

// The window (protocol 3). A streaming host keeps up to `window` COLUMN runs in flight without
// waiting for their answers (go-back-N). The target acts on frames in the order they arrive and
// keeps nothing out of order: a run is stored when it starts at or before the entries its column
// already holds (a run's entries are a pure function of column and offset, so an overlap rewrites
// the same values), and a run past them (one before it was lost), for a column not scheduled, or
// after the end of the solve is answered with STATUS and not stored. So every answer is a
// cumulative acknowledgement (shooter_received, following_received) and the host resends from
// there; the one-answer retransmission cache still serves a repeated sequence number. Nothing of
// this needs memory on the target beyond its one frame buffer: what bounds the window is the
// board's link, which must hold the window's requests and answers while the session works.
inline constexpr uint8_t kMaxWindow = 32;

struct BeginScene {
  uint16_t patch_count;
  uint8_t channel_count;
  SolveMode mode;
};

// PATCHES: first, count, then count records of area u32, reflectance u16 × channels,
// emission u32 × channels.
struct PatchRun {
  uint16_t first;
  uint16_t count;
};
constexpr size_t patch_record_bytes(uint8_t channels) { return 4u + 6u * channels; }

// COLUMN: column u16, shift u8 (the top bit: kColumnZeroRuns), offset u16, count u16, then the
// run's count entries, from offset on, in one of two bodies:
//  - dense: count mantissas u16;
//  - zero runs: records of u8 zeros, u8 literals, then that many mantissas u16, standing for
//    `zeros` entries of 0 followed by the literals. The records cover exactly count entries and
//    none is empty (0, 0), so a body has one reading and every record moves it forward.
// A room with blocks has about half its factors exactly 0 (hidden and coplanar pairs, and more at
// 8 bits); zero runs send each run of them in two bytes instead of two bytes an entry. The host
// chooses per run; the target stores both into the same dense column. Measured on that box (534
// patches, 16-bit factors, 48% zeros): these records take 0.56 of the dense bytes, a bitmap of the
// nonzero entries plus their mantissas 0.59, variable-length counts no less than u8 ones.
struct ColumnRun {
  uint16_t column;
  uint8_t shift;   // 0..kColumnShiftMax: seven bits on the wire
  bool zero_runs;  // the body is zero-run records, else dense
  uint16_t offset;
  uint16_t count;
};
inline constexpr size_t kColumnRunHeaderBytes = 7;
inline constexpr uint8_t kColumnZeroRuns = 0x80;
inline constexpr size_t kZeroRunRecordHeaderBytes = 2;
inline constexpr uint8_t kZeroRunMax = 0xFF;  // zeros, or literals, in one record

struct ZeroRunRecord {
  uint8_t zeros;
  uint8_t literal_count;
  const uint8_t* literals;  // literal_count mantissas, u16 little-endian
};

// Reads a zero-run body one record at a time, checking each before handing it out: never past
// the body's end, never past `count` entries, never an empty record.
class ZeroRunReader {
 public:
  ZeroRunReader(const uint8_t* body, size_t size, uint16_t count) : body_(body), size_(size), count_(count) {}
  // The next record; false at the end of the body or at a malformed record (then complete() is
  // false and record_offset() says where it starts).
  bool next(ZeroRunRecord* record);
  // The body ended exactly where its count did, and nothing malformed was met.
  bool complete() const { return ok_ && at_ == size_ && entries_ == count_; }
  size_t record_offset() const { return at_; }  // bytes from the body's start

 private:
  const uint8_t* body_;
  size_t size_;
  uint16_t count_;
  size_t at_ = 0;
  uint32_t entries_ = 0;
  bool ok_ = true;
};

// Encodes mantissas[0, available) as zero-run records into out, as many entries as `capacity`
// bytes hold (records whole, never cut). Returns the bytes written and sets *covered to the
// entries they stand for.
size_t encode_zero_runs(const uint16_t* mantissas, uint16_t available, uint8_t* out, size_t capacity, uint16_t* covered);

struct SolveRequest {
  uint32_t tolerance_q32;
  uint32_t max_shots;
  uint8_t flags;  // kSolveLookahead
};
// Choose each shooter one shot early (solver_start's lookahead), so a streaming host can send the
// following column while the target shoots.
inline constexpr uint8_t kSolveLookahead = 0x01;

struct ResultRequest {
  uint16_t first;
  uint16_t count;
};

struct ErrorReply {
  ErrorCode code;
  uint16_t detail;
  uint32_t value;
};

inline constexpr size_t kStatusReplyBytes = 43;  // STATUS_REPLY's payload, for sizing answer queues

struct StatusReply {
  TargetState state;
  uint16_t shooter;           // the next shooter: its column is wanted when state is need_column
  uint16_t following;         // streaming with lookahead: the shooter after it (kNoPatch: none)
  uint16_t shooter_received;  // streaming: entries of each of those columns the target holds
  uint16_t following_received;
  uint32_t shots;
  uint64_t emitted_power;
  uint64_t unshot_power;
  int64_t residue_q16;
  uint32_t saturations;
  uint8_t stop;          // fw::StopReason
  uint8_t solver_error;  // fw::SolverError
};

// RESULT: first, count, channels, then count · channels radiosity values u32.
struct ResultRun {
  uint16_t first;
  uint16_t count;
  uint8_t channels;
};
inline constexpr size_t kResultRunHeaderBytes = 5;

// Fixed-size payloads: encode returns the bytes written (0 if out is too small); decode is true
// only when the payload is exactly one well-formed message.
size_t encode(const HelloReply& m, uint8_t* out, size_t capacity);
bool decode(const uint8_t* in, size_t size, HelloReply* m);
size_t encode(const BeginScene& m, uint8_t* out, size_t capacity);
bool decode(const uint8_t* in, size_t size, BeginScene* m);
size_t encode(const SolveRequest& m, uint8_t* out, size_t capacity);
bool decode(const uint8_t* in, size_t size, SolveRequest* m);
size_t encode(const ResultRequest& m, uint8_t* out, size_t capacity);
bool decode(const uint8_t* in, size_t size, ResultRequest* m);
size_t encode(const ErrorReply& m, uint8_t* out, size_t capacity);
bool decode(const uint8_t* in, size_t size, ErrorReply* m);
size_t encode(const StatusReply& m, uint8_t* out, size_t capacity);
bool decode(const uint8_t* in, size_t size, StatusReply* m);
// HELLO's payload is the host's protocol version alone.
size_t encode_hello(uint16_t protocol_version, uint8_t* out, size_t capacity);
bool decode_hello(const uint8_t* in, size_t size, uint16_t* protocol_version);

// Headers of the runs; the records follow. decode checks that exactly the records announced follow.
size_t encode(const PatchRun& m, uint8_t* out, size_t capacity);
bool decode(const uint8_t* in, size_t size, uint8_t channels, PatchRun* m);
size_t encode(const ColumnRun& m, uint8_t* out, size_t capacity);
// Checks the body too: dense, exactly count mantissas; zero runs, records covering exactly count
// entries (a ZeroRunReader reaches complete()). On failure, *malformed_at (if given) is the
// payload offset where it stops making sense: the body's start, or the bad record's.
bool decode(const uint8_t* in, size_t size, ColumnRun* m, size_t* malformed_at = nullptr);
size_t encode(const ResultRun& m, uint8_t* out, size_t capacity);
bool decode(const uint8_t* in, size_t size, ResultRun* m);

// The most records of each run that fit one payload.
constexpr uint16_t patches_per_payload(size_t max_payload, uint8_t channels) {
  return static_cast<uint16_t>((max_payload - 4) / patch_record_bytes(channels));
}
// (Dense: a zero-run run may hold more.)
constexpr uint16_t mantissas_per_payload(size_t max_payload) {
  return static_cast<uint16_t>((max_payload - kColumnRunHeaderBytes) / 2);
}
constexpr uint16_t results_per_payload(size_t max_payload, uint8_t channels) {
  return static_cast<uint16_t>((max_payload - kResultRunHeaderBytes) / (4u * channels));
}

}  // namespace radbake::protocol
