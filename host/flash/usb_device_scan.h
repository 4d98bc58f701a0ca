// Internal to host/flash: walking libusb's device list for one VID:PID, and finding an interface
// by class 0xFF, subclass 0 and protocol in a configuration descriptor.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>

#include "transport/usb_ids.h"

struct libusb_device;
struct libusb_device_descriptor;
struct libusb_config_descriptor;
struct libusb_context;

namespace radbake::flash {

// The reset interface picotool asks running firmware to reboot through (firmware/usb/reset_interface.h).
inline constexpr std::uint8_t kResetInterfaceProtocol = 0x01;
inline constexpr std::uint8_t kResetRequestBootsel = 0x01;

struct FoundInterface {
  std::uint8_t number = 0;
  std::uint8_t endpoint_out = 0;  // 0 when the interface has no bulk endpoints
  std::uint8_t endpoint_in = 0;
};

// The first vendor interface (class 0xFF, subclass 0) with `protocol` and `bulk_endpoints`
// bulk endpoints (0, or 2: one OUT and one IN).
std::optional<FoundInterface> find_interface(const libusb_config_descriptor& config, std::uint8_t protocol, int bulk_endpoints);

// Calls `visit` for each attached device with `id`, until it returns true; `context` is the
// session the devices belong to. FlashError(io) when libusb cannot start or list.
void scan_usb_devices(UsbId id, const std::function<bool(libusb_device*, const libusb_device_descriptor&)>& visit,
                      libusb_context* context = nullptr);

}  // namespace radbake::flash
