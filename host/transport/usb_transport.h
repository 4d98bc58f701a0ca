// A target on USB bulk endpoints, through libusb: the board's vendor-class interface with one
// bulk OUT and one bulk IN endpoint carries the byte stream, split into transfers.
//
// Contract with the firmware: a burst of bytes ends with a short packet, or with a zero-length
// packet when it filled its last packet (write() does the same towards the board). An IN
// transfer here asks for 64 packets and completes on the first short one; a reply that ends on a
// full packet without a zero-length packet after it reaches read() only when its timeout runs out.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "transport/pending_bytes.h"
#include "transport/target_spec.h"
#include "transport/transport.h"
#include "transport/usb_interface.h"

namespace radbake {

class Deadline;

struct UsbOptions {
  std::chrono::milliseconds write_timeout{2000};  // for one write() call, all chunks together
};

class UsbTransport final : public Transport {
 public:
  // Finds the device by VID:PID (and serial number, when given), claims its vendor interface and
  // detaches a kernel driver bound to it. Throws TransportError: not_found (nothing attached, no
  // such serial, or no suitable interface), permission (names the udev rule), io (claimed by
  // someone else). Throws std::invalid_argument when several devices match and no serial says
  // which one: the message lists their serials.
  explicit UsbTransport(const UsbTarget& target, UsbOptions options = {});
  ~UsbTransport() override;
  UsbTransport(const UsbTransport&) = delete;
  UsbTransport& operator=(const UsbTransport&) = delete;

  // With the serial read from the device, so the same board can be found again.
  std::string describe() const override;
  void write(std::span<const std::uint8_t> bytes) override;
  std::size_t read(std::span<std::uint8_t> out, std::chrono::milliseconds timeout) override;

  // The interface and endpoints found in the descriptors.
  const UsbBulkInterface& link() const { return link_; }

 private:
  struct Device;
  int transfer(std::uint8_t endpoint, std::uint8_t* data, int length, unsigned timeout_ms, int& transferred);
  std::size_t send_some(const std::uint8_t* data, std::size_t length, std::size_t sent_before, std::size_t total,
                        const Deadline& deadline);

  std::unique_ptr<Device> device_;
  UsbBulkInterface link_;
  std::string description_;
  UsbOptions options_;
  std::vector<std::uint8_t> receive_buffer_;  // a whole number of IN packets
  PendingBytes pending_;
};

}  // namespace radbake
