// A board's main loop in miniature, for the stack's tests on the fake controller: bytes from one
// of the stack's receive queues (bulk or HID) into a session, its answers into the same
// interface's send queue.
#pragma once

#include <cstddef>
#include <cstdint>

#include "radbake/protocol/frame.h"
#include "session/session.h"
#include "usb/hid_class.h"
#include "usb/vendor_class.h"

namespace radbake::fw::usb::test {

inline constexpr std::uint16_t kSessionPayload = 512;
inline constexpr std::uint32_t kSessionId = 0x5EED1234;

struct SessionOverUsb {
  alignas(8) std::uint8_t arena[4096];
  std::uint8_t receive[protocol::frame_wire_bytes(kSessionPayload)];
  std::uint8_t scratch[kSessionPayload + protocol::kFrameOverhead];
  std::uint8_t answer[protocol::frame_wire_bytes(kSessionPayload)];
  Session session;
  bool hid;

  explicit SessionOverUsb(bool over_hid) : hid(over_hid) {
    const SessionIdentity id{"usbtest", 0, 1, 0, 0xB11D, hid ? protocol::LinkKind::usb_hid : protocol::LinkKind::usb_bulk,
                             kSessionId};
    session_init(session, id, {arena, sizeof arena, receive, scratch, answer, kSessionPayload}, {this, &SessionOverUsb::send});
  }
  SessionOverUsb(const SessionOverUsb&) = delete;
  SessionOverUsb& operator=(const SessionOverUsb&) = delete;

  static void send(void* self, const std::uint8_t* bytes, std::size_t n) {
    if (static_cast<SessionOverUsb*>(self)->hid) hid_write(bytes, n);
    else vendor_write(bytes, n);
  }
  // Everything the interface's receive queue holds, to the session.
  void pump() {
    std::uint8_t bytes[256];
    for (int rounds = 0; rounds < 1000; ++rounds) {
      const std::size_t n = hid ? hid_read(bytes, sizeof bytes) : vendor_read(bytes, sizeof bytes);
      if (n == 0) return;
      session_receive(session, bytes, n);
    }
  }
};

}  // namespace radbake::fw::usb::test
