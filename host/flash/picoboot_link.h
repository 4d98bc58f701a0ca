// The seam between the PICOBOOT client and a device: the interface's two bulk endpoints and its
// two control requests. picoboot_usb.h is the libusb side; tests put a device model behind it.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

#include "flash/picoboot_commands.h"

namespace radbake::flash {

enum class LinkResult {
  ok,
  stalled,  // the device refused (a halted endpoint): GET_COMMAND_STATUS says why
  gone,     // the device left the bus
  timeout,  // no answer in the link's time
  failed,   // any other transfer failure
};

class PicobootLink {
 public:
  virtual ~PicobootLink() = default;
  virtual LinkResult bulk_out(std::span<const std::uint8_t> bytes) = 0;
  // Reads up to into.size() bytes (one transfer); `received` says how many came.
  virtual LinkResult bulk_in(std::span<std::uint8_t> into, std::size_t& received) = 0;
  // GET_COMMAND_STATUS's 16 bytes, nullopt if the request failed.
  virtual std::optional<std::array<std::uint8_t, picoboot::kStatusBytes>> command_status() = 0;
  // INTERFACE_RESET: the endpoints unstalled, the device ready for a new command.
  virtual LinkResult interface_reset() = 0;
};

}  // namespace radbake::flash
