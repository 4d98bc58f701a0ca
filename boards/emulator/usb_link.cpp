#include "usb_link.h"

#include <initializer_list>

#include "usb/hid_class.h"
#include "usb/vendor_class.h"
#include "usbredir_dcd.h"

namespace radbake::emulator {
namespace {

void write_to_host(void* context, const uint8_t* bytes, size_t length) {
  // What does not fit the stack's send queue is dropped (and counted by it): the host's
  // retransmission recovers it, as on a board.
  if (static_cast<UsbLink*>(context)->hid) fw::usb::hid_write(bytes, length);
  else fw::usb::vendor_write(bytes, length);
}

}  // namespace

fw::LinkWriter usb_link_writer(UsbLink& link) { return {&link, write_to_host}; }

bool usb_link_receive(UsbLink& link, fw::Session& session) {
  uint8_t bytes[256];
  bool any = false;
  for (bool hid : {false, true}) {
    for (;;) {
      const size_t n = hid ? fw::usb::hid_read(bytes, sizeof bytes) : fw::usb::vendor_read(bytes, sizeof bytes);
      if (n == 0) break;
      link.hid = hid;
      fw::session_switch_link(session, hid ? protocol::LinkKind::usb_hid : protocol::LinkKind::usb_bulk);
      fw::session_receive(session, bytes, n);
      any = true;
    }
  }
  return any;
}

bool usb_link_turn(UsbLink& link, fw::Session& session) {
  if (!usbredir_service()) return false;
  while (usb_link_receive(link, session))
    if (!usbredir_service()) return false;
  return usbredir_service();  // the answers the session queued last
}

}  // namespace radbake::emulator
