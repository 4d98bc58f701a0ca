#include "usb_link.h"

#include <poll.h>
#include <stdio.h>

#include <cerrno>
#include <cstdlib>
#include <initializer_list>

#include "usb/hid_class.h"
#include "usb/reset_interface.h"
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

// The reset interface's board hook (firmware/usb/reset_interface.h) on the emulator: it has no
// boot ROM to reboot into and no flash to boot from, so it says what was asked on stderr and
// carries on as it was (the request has been acknowledged; the session and the link are kept).
// The host then waits in vain for 2e8a:0003 and its `radbake flash` times out, naming the wait.
// Here rather than in a file of its own: this object is linked wherever the stack is (a static
// library's lone hook would come after the stack's library asked for it, and not be found).
void radbake::fw::board_reboot(bool to_bootsel, uint8_t disable_mask) {
  if (to_bootsel)
    fprintf(stderr,
            "radbake-emulator: reset interface: reboot into BOOTSEL asked (interfaces mask 0x%02x); an emulator has no boot "
            "ROM, carrying on\n",
            disable_mask);
  else fprintf(stderr, "radbake-emulator: reset interface: reboot asked; an emulator has no flash to boot, carrying on\n");
}
