// The HID interface's byte stream, in 64-byte reports framed as radbake/protocol/hid_report.h
// says: byte 0 the count of stream bytes (1..63) in bytes 1..63, the rest zero; 0 means none.
#pragma once

#include <stddef.h>
#include <stdint.h>

namespace radbake::fw::usb {

// Takes up to `capacity` bytes the host's OUT reports carried.
size_t hid_read(uint8_t* out, size_t capacity);

// Queues bytes to go out in IN reports; returns how many fitted, none while
// the device is not configured (the rest are dropped and counted).
size_t hid_write(const uint8_t* bytes, size_t length);

// OUT reports dropped for a length byte above 63 or above what arrived, since boot.
uint32_t hid_malformed_reports();
uint32_t hid_dropped_bytes();

}  // namespace radbake::fw::usb
