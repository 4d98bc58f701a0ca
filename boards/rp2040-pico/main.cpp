// The Pico's main loop: the USB stack (firmware/usb) and the firmware's session
// (firmware/session) in one context, polled. Each turn delivers the controller's events, then
// feeds the session what arrived on the vendor interface or the HID interface; a running solve
// takes one shot per turn otherwise; with nothing to do the core sleeps until the controller
// raises an event.
//
// A host talks over one interface at a time (`--target usb` or `--target hid`), and the session
// answers on the one it last heard from. HELLO names the link, so when the host moves to the
// other interface the session starts over, under a new session id: state built over one
// interface is not silently carried to the other.
#include <stddef.h>
#include <stdint.h>

#include "board.h"
#include "pico_board.h"
#include "session/session.h"
#include "usb/hid_class.h"
#include "usb/usbd.h"
#include "usb/vendor_class.h"

namespace {

using namespace radbake;

// The board's memory, placed by the linker script; nothing is allocated at run time.
fw::SessionStorage<board::kArenaBytes, board::kMaxPayload> g_memory;
fw::Session g_session;
uint8_t g_unique_id[board::kUniqueIdBytes];
protocol::LinkKind g_link = protocol::LinkKind::usb_bulk;
uint32_t g_session_id;

constexpr fw::usb::UsbIdentity kUsbIdentity{
    board::kUsbProduct, fw::usb::bcd_release(fw::kFirmwareMajor, fw::kFirmwareMinor, fw::kFirmwarePatch),
    g_unique_id, board::kUniqueIdBytes};

extern "C" void radbake_board_link_write(void*, const uint8_t* bytes, size_t length) {
  if (g_link == protocol::LinkKind::usb_hid)
    fw::usb::hid_write(bytes, length);
  else
    fw::usb::vendor_write(bytes, length);
}

void start_session(protocol::LinkKind link) {
  g_link = link;
  ++g_session_id;
  const fw::SessionIdentity identity{board::kTargetName, fw::kFirmwareMajor, fw::kFirmwareMinor,
                                     fw::kFirmwarePatch, RADBAKE_BUILD_ID, link, g_session_id};
  const fw::SessionMemory memory = g_memory.memory();
  fw::session_init(g_session, identity, memory, fw::LinkWriter{nullptr, radbake_board_link_write});
}

// Bytes that arrived on `link`, to the session (restarted first if the host changed interface).
void deliver(protocol::LinkKind link, const uint8_t* bytes, size_t n) {
  if (link != g_link) start_session(link);
  fw::session_receive(g_session, bytes, n);
}

}  // namespace

extern "C" [[noreturn]] void radbake_board_main() {
  asm volatile("cpsid i" ::: "memory");  // polled: interrupts only wake the core (usb_wait)
  board::clocks_init();
  board::read_flash_unique_id(g_unique_id);
  g_session_id = board::random_word();
  start_session(protocol::LinkKind::usb_bulk);

  fw::usb::usbd_init(kUsbIdentity);

  for (;;) {
    board::usb_poll();
    uint8_t bytes[64];
    size_t n = fw::usb::vendor_read(bytes, sizeof bytes);
    if (n > 0) {
      deliver(protocol::LinkKind::usb_bulk, bytes, n);
      continue;
    }
    n = fw::usb::hid_read(bytes, sizeof bytes);
    if (n > 0) {
      deliver(protocol::LinkKind::usb_hid, bytes, n);
    } else if (g_session.state == protocol::TargetState::solving) {
      fw::session_poll(g_session, 1);
    } else {
      board::usb_wait();
    }
  }
}
