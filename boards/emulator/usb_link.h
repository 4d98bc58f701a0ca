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

// Hands what the two interfaces received to the session; true if there was anything.
bool usb_link_receive(UsbLink& link, fw::Session& session);

// One turn of the board's loop over usb-redir (usbredir_dcd.h): what the peer sent goes through
// the stack to the session, and the answers back out, until nothing moves. The stack's receive
// queue is smaller than a frame, so one large OUT request takes several rounds before the peer
// has reason to send anything new. False once the peer has hung up.
bool usb_link_turn(UsbLink& link, fw::Session& session);

}  // namespace radbake::emulator
