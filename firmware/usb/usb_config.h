// The USB stack's per-application configuration: identity, endpoint numbering, buffer sizes.
// One header, as TinyUSB's tusb_config.h: a board with a different controller or less RAM changes
// these numbers, not the stack.
#pragma once

#include <stddef.h>
#include <stdint.h>

namespace radbake::fw::usb::config {

// 1209:0002, the pid.codes test PID the host looks for (host/transport/usb_ids.h explains it and
// says where else to change it; tests/usb checks the two agree).
inline constexpr uint16_t kVendorId = 0x1209;
inline constexpr uint16_t kProductId = 0x0002;
inline constexpr const char* kManufacturer = "radbake";

// Full speed: EP0 and every data endpoint move 64-byte packets.
inline constexpr uint16_t kMaxPacket0 = 64;
inline constexpr uint16_t kMaxPacket = 64;
inline constexpr uint8_t kMaxPowerMilliamps = 100;

// Interface 0: the vendor interface (class 0xFF) the host's libusb transport claims.
inline constexpr uint8_t kVendorInterface = 0;
inline constexpr uint8_t kBulkOut = 0x01;
inline constexpr uint8_t kBulkIn = 0x81;
// Interface 1: the HID interface the host's hidapi transport opens (usage page 0xFF00).
inline constexpr uint8_t kHidInterface = 1;
inline constexpr uint8_t kHidOut = 0x02;
inline constexpr uint8_t kHidIn = 0x82;
inline constexpr uint8_t kHidIntervalMs = 1;
inline constexpr uint16_t kHidUsagePage = 0xFF00;  // vendor-defined (host: radbake_hid_usage_page)

// Control transfers are answered from one buffer: the largest descriptor must fit.
inline constexpr size_t kControlBufferBytes = 128;
// The longest string a descriptor carries (UTF-16LE doubles it, plus two header bytes).
inline constexpr size_t kStringCharsMax = 31;
// The board's unique id, hex-encoded into the serial number: at most this many bytes.
inline constexpr size_t kUniqueIdBytesMax = 15;

// Byte queues between the stack and the session. OUT is flow-controlled (the endpoint is left
// un-armed, so the controller NAKs, while the queue cannot take a packet), so a few packets do;
// IN must hold the session's largest answer, a frame of the board's largest payload.
inline constexpr size_t kRxQueueBytes = 1024;
inline constexpr size_t kTxQueueBytes = 8192;
// Bytes handed to the controller in one bulk IN transfer (whole packets).
inline constexpr size_t kBulkInChunk = 8 * kMaxPacket;

static_assert(kControlBufferBytes >= kMaxPacket, "a HID report must fit the control buffer (GET_REPORT)");
static_assert(kBulkInChunk % kMaxPacket == 0 && kBulkInChunk <= 0xFFFF, "bulk IN chunks are whole packets, one transfer");
static_assert(kRxQueueBytes >= kMaxPacket, "the receive queues must hold a packet, or OUT is never armed");
static_assert(2 + 2 * kStringCharsMax <= kControlBufferBytes && 2 * kUniqueIdBytesMax <= kStringCharsMax,
              "the longest string and the serial number must fit the control buffer");

}  // namespace radbake::fw::usb::config
