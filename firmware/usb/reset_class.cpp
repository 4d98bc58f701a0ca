// The reset interface's driver (reset_interface.h): a request is checked on its SETUP and carried
// out after its status stage.
#include "usb/class_driver.h"
#include "usb/reset_interface.h"
#include "usb/usbd.h"

namespace radbake::fw::usb {
namespace {

struct PendingReboot {
  bool armed;
  bool to_bootsel;
  uint8_t disable_mask;
};

PendingReboot g_pending;

}  // namespace

void reset_cancel() { g_pending = PendingReboot{}; }

ControlAnswer reset_control_request(const SetupPacket& s) {
  // Host to device, no data stage, and only on a configured device (the interface is part of
  // the configuration).
  if (is_in(s) || s.length != 0 || !usbd_configured()) return kStall;
  switch (s.request) {
    case kResetRequestBootsel:
      if (s.value > 0x7F) return kStall;  // pico-sdk's activity-LED bits: this board has no LED to offer
      g_pending = {true, true, static_cast<uint8_t>(s.value)};
      return {true, 0};
    case kResetRequestFlash:
      if (s.value != 0) return kStall;
      g_pending = {true, false, 0};
      return {true, 0};
    default: return kStall;
  }
}

void reset_status_done() {
  if (!g_pending.armed) return;
  const PendingReboot p = g_pending;
  g_pending = PendingReboot{};
  board_reboot(p.to_bootsel, p.disable_mask);
}

}  // namespace radbake::fw::usb
