// The vendor interface's byte stream: bulk OUT into a receive queue, a send queue out on bulk IN.
// The host's libusb transport (host/transport/usb_transport.*) is the other end.
#pragma once

#include <stddef.h>
#include <stdint.h>

namespace radbake::fw::usb {

// Takes up to `capacity` received bytes. Reading frees room, which lets the host send again.
size_t vendor_read(uint8_t* out, size_t capacity);

// Queues bytes for the host and starts sending; returns how many fitted, none while
// the device is not configured (the rest are dropped
// and counted: the protocol's retransmission recovers them).
size_t vendor_write(const uint8_t* bytes, size_t length);

// Bytes vendor_write could not queue since boot.
uint32_t vendor_dropped_bytes();

}  // namespace radbake::fw::usb
