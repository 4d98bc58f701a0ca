// The USB stack's per-application configuration: endpoint numbering, buffer sizes, the
// manufacturer string. One header, as TinyUSB's tusb_config.h: a board with a different controller
// or less RAM changes these numbers, not the stack. What the host looks for is not here but in
// shared/ (radbake/usb_identity.h: VID, PID, the interfaces' class and usage page;
// radbake/protocol/hid_report.h: the reports).
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "radbake/protocol/hid_report.h"

namespace radbake::fw::usb::config {

inline constexpr const char* kManufacturer = "radbake";

// Full speed: EP0 and every data endpoint move 64-byte packets.
inline constexpr uint16_t kMaxPacket0 = 64;
inline constexpr uint16_t kMaxPacket = 64;
inline constexpr uint8_t kMaxPowerMilliamps = 100;

// Interface 0: the vendor interface (kUsbBulkInterfaceClass) the host's libusb transport claims.
inline constexpr uint8_t kVendorInterface = 0;
inline constexpr uint8_t kBulkOut = 0x01;
inline constexpr uint8_t kBulkIn = 0x81;
// Interface 1: the HID interface the host's hidapi transport opens (usage page kHidUsagePage).
inline constexpr uint8_t kHidInterface = 1;
inline constexpr uint8_t kHidOut = 0x02;
inline constexpr uint8_t kHidIn = 0x82;
inline constexpr uint8_t kHidIntervalMs = 1;
// Interface 2: picotool's reset interface (usb/reset_interface.h), no endpoints. Last, so the
// numbers of the two interfaces above stay what hosts already know.
inline constexpr uint8_t kResetInterface = 2;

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

static_assert(protocol::kHidReportBytes == kMaxPacket, "a HID report is one interrupt packet");
static_assert(kControlBufferBytes >= protocol::kHidReportBytes, "a HID report must fit the control buffer (GET_REPORT)");
static_assert(kBulkInChunk % kMaxPacket == 0 && kBulkInChunk <= 0xFFFF, "bulk IN chunks are whole packets, one transfer");
static_assert(kRxQueueBytes >= kMaxPacket, "the receive queues must hold a packet, or OUT is never armed");
static_assert(2 + 2 * kStringCharsMax <= kControlBufferBytes && 2 * kUniqueIdBytesMax <= kStringCharsMax,
              "the longest string and the serial number must fit the control buffer");

}  // namespace radbake::fw::usb::config
