#include "usb_link.h"

#include <poll.h>

#include <cerrno>
#include <cstdlib>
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

size_t UsbRedirPort::read(fw::Session& session, uint8_t* bytes, size_t capacity) {
  if (unplugged || !usbredir_service()) {
    unplugged = true;
    return 0;
  }
  for (bool hid : {false, true}) {
    const size_t n = hid ? fw::usb::hid_read(bytes, capacity) : fw::usb::vendor_read(bytes, capacity);
    if (n == 0) continue;
    link.hid = hid;
    fw::session_switch_link(session, hid ? protocol::LinkKind::usb_hid : protocol::LinkKind::usb_bulk);
    return n;
  }
  return 0;
}

void UsbRedirPort::wait(fw::Session&) {
  if (unplugged) return;
  const int deadline = usbredir_wait_ms();
  pollfd p{connection, usbredir_poll_events(), 0};
  if (::poll(&p, 1, deadline >= 0 ? deadline : idle_wait_ms) < 0 && errno != EINTR) std::exit(1);  // as the stream links
}

void UsbRedirPort::turn_done(fw::Session&) {
  // The answers the session queued this turn.
  if (!unplugged && !usbredir_service()) unplugged = true;
}

}  // namespace radbake::emulator
