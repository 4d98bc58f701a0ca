// What every board's main does around the firmware's session, written once: the session's
// identity (the board's name, this firmware's version, the image's build id, the link and a
// session id that differs on every boot) and the main loop. A turn of the loop hands what the
// link received to the session first, since the host waits on each answer; otherwise a running
// solve takes its shots; with nothing to do the board waits on its link.
//
// The board's side is a port: a type with the members below, called from the loop, which is a
// template so a port's calls inline into the board's main (no indirect calls, which the images'
// stack bound must resolve, and a QEMU board's timed shot is what it times by hand):
//
//   static constexpr size_t kReadBytes;  // how many bytes one turn takes from the link at most
//   size_t read(Session&, uint8_t* bytes, size_t capacity);
//                                        // what has arrived, up to capacity, without waiting; 0: nothing
//   void wait(Session&);                 // until bytes may have arrived (or at once, if it cannot tell)
//   void shot(Session&);                 // optional: one turn's shots of a running solve
//                                        //   (default: session_poll(session, 1))
//   void turn_done(Session&);            // optional: after every turn, whatever it did
//
// Header-only (an INTERFACE library, as pico-sdk's components): it is compiled in the board's own
// translation unit, with the board's flags.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "radbake/protocol/messages.h"
#include "session/session.h"
#include "version.h"

namespace radbake::fw {

// A session id from a boot's random word (a launcher's nonce, a clock, a ring oscillator): never
// 0, which means "no session yet" on the wire.
constexpr uint32_t session_id_from(uint32_t random_word) { return random_word != 0 ? random_word : 1u; }

// The identity a board's session reports in HELLO: `target_name` (up to 15 characters), the
// firmware's version (version.h), the image's `build_id` (RADBAKE_BUILD_ID), on `link`.
constexpr SessionIdentity board_session_identity(const char* target_name, uint32_t build_id, protocol::LinkKind link,
                                                 uint32_t session_id) {
  return {target_name, kFirmwareMajor, kFirmwareMinor, kFirmwarePatch, build_id, link, session_id};
}

// One turn of the board's loop (see above).
template <class Port>
void board_loop_turn(Session& session, Port& port) {
  uint8_t bytes[Port::kReadBytes];
  const size_t n = port.read(session, bytes, sizeof bytes);
  if (n > 0) {
    session_receive(session, bytes, n);
  } else if (session.state == protocol::TargetState::solving) {
    if constexpr (requires { port.shot(session); }) port.shot(session);
    else session_poll(session, 1);
  } else {
    port.wait(session);
  }
  if constexpr (requires { port.turn_done(session); }) port.turn_done(session);
}

// The board's main loop: turns, for as long as the board runs (a port that finds its link gone
// ends the program itself).
template <class Port>
[[noreturn]] void board_loop_run(Session& session, Port& port) {
  for (;;) board_loop_turn(session, port);
}

}  // namespace radbake::fw
