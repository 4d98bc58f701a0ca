// The Pico's main: the USB stack (firmware/usb) and the firmware's session (firmware/session) in
// one context, polled, run by the boards' one loop (firmware/board/board_loop.h). Its port's read
// delivers the controller's events, then takes what arrived on the vendor interface or else the
// HID interface; with nothing to do the core sleeps until the controller raises an event.
//
// A host talks over one interface at a time (`--target usb` or `--target hid`), and the session
// answers on the one it last heard from. One session serves both, as on the emulator's USB board
// (boards/emulator/usb_link.h): when the host moves to the other interface, HELLO names the new
// link from then on and the session forgets its cached answer and any partial frame
// (session_switch_link), but keeps its id and what it holds.
#include <stddef.h>
#include <stdint.h>

#include "board.h"
#include "board/board_loop.h"
#include "dcd_rp2040.h"
#include "pico_board.h"
#include "radbake/build_id_record.h"
#include "session/session.h"
#include "usb/hid_class.h"
#include "usb/usb_config.h"
#include "usb/usbd.h"
#include "usb/vendor_class.h"

namespace {

using namespace radbake;

// The board's memory, placed by the linker script; nothing is allocated at run time.
fw::SessionStorage<board::kArenaBytes, board::kMaxPayload> g_memory;
fw::Session g_session;
uint8_t g_unique_id[board::kUniqueIdBytes];
protocol::LinkKind g_link = protocol::LinkKind::usb_bulk;

constexpr fw::usb::UsbIdentity kUsbIdentity{board::kUsbProduct,
                                            fw::usb::bcd_release(fw::kFirmwareMajor, fw::kFirmwareMinor, fw::kFirmwarePatch),
                                            g_unique_id, board::kUniqueIdBytes};

// The image's build id where a host holding the UF2 finds it (radbake flash checks the flashed
// board's HELLO against it).
[[gnu::used]] const BuildIdRecord kBuildIdRecord = build_id_record(RADBAKE_BUILD_ID);

extern "C" void radbake_board_link_write(void*, const uint8_t* bytes, size_t length) {
  if (g_link == protocol::LinkKind::usb_hid) fw::usb::hid_write(bytes, length);
  else fw::usb::vendor_write(bytes, length);
}

// The session answers on `link` from now on.
void switch_link(protocol::LinkKind link) {
  g_link = link;
  fw::session_switch_link(g_session, link);
}

// The two interfaces as the loop's port.
struct UsbPort {
  static constexpr size_t kReadBytes = 64;

  // Bytes that arrived on the vendor interface, else on the HID interface; the session moves to
  // the interface they came on first.
  size_t read(fw::Session&, uint8_t* bytes, size_t capacity) {
    fw::usb::rp2040::dcd_poll();
    size_t n = fw::usb::vendor_read(bytes, capacity);
    if (n > 0) {
      if (g_link != protocol::LinkKind::usb_bulk) switch_link(protocol::LinkKind::usb_bulk);
      return n;
    }
    n = fw::usb::hid_read(bytes, capacity);
    if (n > 0 && g_link != protocol::LinkKind::usb_hid) switch_link(protocol::LinkKind::usb_hid);
    return n;
  }
  void wait(fw::Session&) { fw::usb::rp2040::dcd_wait(); }
};

}  // namespace

extern "C" [[noreturn]] void radbake_board_main() {
  asm volatile("cpsid i" ::: "memory");     // polled: interrupts only wake the core (dcd_wait)
  asm volatile("" ::"r"(&kBuildIdRecord));  // referenced, so --gc-sections keeps the record
  board::clocks_init();
  board::read_flash_unique_id(g_unique_id);
  // One session from boot on, under an id that differs on every boot; bulk until the host speaks HID.
  fw::session_init(
      g_session,
      fw::board_session_identity(board::kTargetName, RADBAKE_BUILD_ID, g_link, fw::session_id_from(board::random_word())),
      g_memory.memory(fw::window_for_answer_queue(fw::usb::config::kTxQueueBytes)),
      fw::LinkWriter{nullptr, radbake_board_link_write});

  fw::usb::usbd_init(kUsbIdentity);

  UsbPort port;
  fw::board_loop_run(g_session, port);
}
