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

BootselRequest g_bootsel;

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
// flash to boot, so a plain reboot is only said on stderr. A reboot into BOOTSEL, when the board
// was given a boot ROM (g_bootsel), is marked for the board's main, which leaves the bus once
// the request's status stage is out; without one, the board says so and carries on as it was
// (the request has been acknowledged; the session and the link are kept), and the host's
// `radbake flash` waits in vain for 2e8a:0003 and times out, naming the wait.
// Here rather than in a file of its own: this object is linked wherever the stack is (a static
// library's lone hook would come after the stack's library asked for it, and not be found).
void radbake::fw::board_reboot(bool to_bootsel, uint8_t disable_mask) {
  using radbake::emulator::g_bootsel;
  if (to_bootsel && g_bootsel.has_bootrom) {
    fprintf(stderr,
            "radbake-emulator: reset interface: reboot into BOOTSEL asked (interfaces mask 0x%02x): leaving the bus "
            "to become the boot ROM\n",
            disable_mask);
    g_bootsel.asked = true;
  } else if (to_bootsel) {
    fprintf(stderr,
            "radbake-emulator: reset interface: reboot into BOOTSEL asked (interfaces mask 0x%02x); an emulator has no boot "
            "ROM, carrying on\n",
            disable_mask);
  } else {
    fprintf(stderr, "radbake-emulator: reset interface: reboot asked; an emulator has no flash to boot, carrying on\n");
  }
}
