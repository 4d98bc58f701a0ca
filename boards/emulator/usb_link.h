// The session's byte stream over the firmware's USB stack: the vendor interface (bulk) and the
// HID interface (reports) carry the same frames, so the board reads both, and answers on the one
// the host last spoke on (a host uses one at a time: radbake's --target usb or hid), which is
// also the link kind its HELLO reports (session_switch_link).
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "session/session.h"

namespace radbake::emulator {

struct UsbLink {
  bool hid = false;  // the last bytes came in HID reports
};

// The session's LinkWriter for `link`.
fw::LinkWriter usb_link_writer(UsbLink& link);

// usb-redir (usbredir_dcd.h) as the boards' loop's port (firmware/board/board_loop.h), the
// emulator's USB board: usbredir_service stands in for the controller's interrupt. A read services
// the connection first, so one OUT request larger than the stack's receive queue comes in over
// several turns that each read, before any turn waits; every turn services again after it, to send
// what the session queued. Unlike the Pico (boards/rp2040-pico/main.cpp), a change of interface
// keeps the session (session_switch_link).
struct UsbRedirPort {
  static constexpr size_t kReadBytes = 256;
  UsbLink& link;
  int connection;           // the usb-redir peer's socket
  int idle_wait_ms = 1000;  // the longest a wait sleeps when the stack sets no deadline
  bool unplugged = false;   // the peer hung up (the device was unplugged): the board's main ends

  size_t read(fw::Session& session, uint8_t* bytes, size_t capacity);
  void wait(fw::Session& session);
  // Eight shots a turn: the host program's turns cost system calls a board's do not.
  void shot(fw::Session& session) { fw::session_poll(session, 8); }
  void turn_done(fw::Session& session);
};

// The reset interface's BOOTSEL request as the emulator takes it (board_reboot, usb_link.cpp).
// Without a boot ROM it is only logged; with one (radbake-emulator --bootrom model) `asked` is set
// and the board's main leaves the bus and serves the boot ROM (bootrom_usbredir.h).
struct BootselRequest {
  bool has_bootrom = false;
  bool asked = false;
};
extern BootselRequest g_bootsel;

}  // namespace radbake::emulator
