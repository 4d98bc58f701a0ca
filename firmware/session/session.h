// The target's side of a host session: frames in, frames out, the solver in between.
//
// Board-independent: the board hands over its static buffers and arena, a way to write bytes,
// and its identity; it feeds received bytes to session_receive and, when nothing arrives, calls
// session_poll so a resident solve makes progress between frames. No heap, no blocking calls.
//
// Memory, all from the board: the arena holds the solver's arrays, then (resident) the quantised
// matrix, n² mantissas and n shifts, or (streaming) two column slots: the next shooter's and the
// one after it, so the host can send a column while the target shoots. The frame buffers are
// sized for the board's largest payload. The window (protocol/messages.h) costs the session no
// memory: it keeps no frame out of order, so what bounds it is the board's link (`window`).
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "radbake/protocol/frame.h"
#include "radbake/protocol/gather.h"
#include "radbake/protocol/messages.h"
#include "solver/gather.h"
#include "solver/southwell.h"

namespace radbake::fw {

struct LinkWriter {
  void* context;
  void (*write)(void* context, const uint8_t* bytes, size_t length);
};

struct SessionIdentity {
  const char* target_name;  // up to 15 characters
  uint8_t firmware_major, firmware_minor, firmware_patch;
  uint32_t build_id;
  protocol::LinkKind link;
  uint32_t session;  // differs on every boot, so the host notices a reset
};

struct SessionMemory {
  uint8_t* arena;  // 4-byte aligned
  size_t arena_bytes;
  uint8_t* receive;  // frame_wire_bytes(max_payload): the decoder's buffer
  uint8_t* scratch;  // max_payload + kFrameOverhead: an answer before stuffing
  uint8_t* answer;   // frame_wire_bytes(max_payload): the last answer, kept for retransmission
  uint16_t max_payload;
  // Streaming COLUMN requests the board's link holds in flight, with their answers, without losing
  // any while the session works (HELLO_REPLY's window; 0 reads as 1, stop-and-wait).
  uint8_t window = 1;
};

// The window of a board whose answers wait in a send queue of `queue_bytes` that drops what does
// not fit (the USB stack's): as many STATUS answers as it holds, at most kMaxWindow.
constexpr uint8_t window_for_answer_queue(size_t queue_bytes) {
  const size_t answers = queue_bytes / protocol::frame_wire_bytes(protocol::kStatusReplyBytes);
  return static_cast<uint8_t>(answers < 1 ? 1 : (answers > protocol::kMaxWindow ? protocol::kMaxWindow : answers));
}

// The static memory a board gives its session: the board chooses the arena and the largest
// payload, the session's rules above size the three frame buffers. A board declares one of these at
// namespace scope (zero-initialised, in .bss: nothing runs at start-up).
template <size_t ArenaBytes, uint16_t MaxPayload>
struct SessionStorage {
  alignas(8) uint8_t arena[ArenaBytes];
  uint8_t receive[protocol::frame_wire_bytes(MaxPayload)];
  uint8_t scratch[MaxPayload + protocol::kFrameOverhead];
  uint8_t answer[protocol::frame_wire_bytes(MaxPayload)];

  // All of it, or (the emulator's profiles) a smaller arena and payload inside it.
  SessionMemory memory(uint8_t window, size_t arena_bytes = ArenaBytes, uint16_t max_payload = MaxPayload) {
    return {arena, arena_bytes, receive, scratch, answer, max_payload, window};
  }
};

inline constexpr uint16_t kNoColumn = protocol::kNoPatch;

struct Session {
  SessionIdentity identity;
  SessionMemory memory;
  LinkWriter link;
  protocol::FrameDecoder decoder{nullptr, 0};

  protocol::TargetState state;
  protocol::SolveMode mode;
  uint16_t patch_count;
  uint8_t channel_count;
  uint16_t patches_loaded;
  uint16_t* mantissas;      // resident: n columns of n; streaming: two slots of n
  uint8_t* shifts;          // resident: one per column
  uint16_t columns_loaded;  // resident: complete columns
  uint16_t column_offset;   // resident: entries of the column in progress
  uint8_t column_shift;     // resident: shift of the column in progress
  struct Slot {
    uint16_t column;  // the patch whose column this slot holds, kNoColumn if none
    uint16_t received;
    uint8_t shift;
  } slots[2];
  uint8_t next_slot;  // which slot holds the next shooter's column
  SolveLimits limits;
  Solver solver;

  // GATHER (protocol/gather.h): the row in progress when one comes in pieces; nothing else is kept
  // per element.
  GatherAccumulator gather;
  uint32_t gather_element;
  bool gather_open;

  bool answered;  // an answer is cached for last_sequence
  uint16_t last_sequence;
  size_t answer_bytes;
  uint8_t payload[protocol::kGatheredPayloadMax];  // small answers (and GATHERED) are built here before framing
  uint8_t refusal[protocol::frame_wire_bytes(sizeof(protocol::ErrorReply) + 8)];  // refusals, framed
};

// Arena bytes a scene needs in a mode: the solver's arrays, then the matrix (resident) or one
// column (streaming). 0 when the counts are out of range. The host decides the mode with it.
size_t session_arena_bytes(protocol::SolveMode mode, uint16_t patch_count, uint8_t channel_count);

void session_init(Session& session, const SessionIdentity& identity, const SessionMemory& memory, LinkWriter link);

// Feeds bytes from the link; answers every complete frame (or refused one) before returning.
void session_receive(Session& session, const uint8_t* bytes, size_t length);

// The host now speaks on another of the board's links (a USB board's bulk and HID interfaces
// serve one session): HELLO reports `link` from now on. A change also forgets the answer kept for
// a retransmission and any partial frame, since what comes on the new link is another host's,
// whose sequence numbers start over. The same link again changes nothing.
void session_switch_link(Session& session, protocol::LinkKind link);

// Runs up to `shot_budget` shots of a resident solve; true while a solve is still running.
bool session_poll(Session& session, uint32_t shot_budget);

}  // namespace radbake::fw
