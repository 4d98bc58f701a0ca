// The type naming a USB device by VID:PID, and the one radbake boards carry (radbake/usb_identity.h
// defines it, for the firmware too, and says why 1209:0002 is only a test ID).
#pragma once

#include <compare>
#include <cstdint>

#include "radbake/usb_identity.h"

namespace radbake {

struct UsbId {
  std::uint16_t vid = 0;
  std::uint16_t pid = 0;
  friend constexpr auto operator<=>(const UsbId&, const UsbId&) = default;
};

inline constexpr UsbId radbake_usb_id{kUsbVendorId, kUsbProductId};

}  // namespace radbake
