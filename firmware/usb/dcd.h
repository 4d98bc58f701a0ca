// The seam between the USB device stack and a chip's USB controller: the device-controller
// driver (DCD), as in TinyUSB. A driver implements the functions below (one driver per image);
// it reports what happens on the bus through one function of the stack, usbd_event.
//
// Endpoint addresses are USB's: number in bits 3-0, bit 7 set for IN. EP0 exists from dcd_init
// on, with config::kMaxPacket0-byte packets, and is never opened or closed by the stack.
// All functions are called from the context that delivers the events (no locking in the stack).
#pragma once

#include <stdint.h>

#include "usb/usb_spec.h"

namespace radbake::fw::usb {

// Brings the controller up, disconnected, address 0, EP0 ready for SETUP packets.
void dcd_init();
// Attaches to the bus (the D+ pull-up on): the host sees the device and resets it.
void dcd_connect();
// Answers to `address` from now on; the stack calls it after SET_ADDRESS's status stage.
void dcd_set_address(uint8_t address);
// (Re)opens a data endpoint: halt cleared, data toggle DATA0, any armed transfer dropped.
bool dcd_edpt_open(uint8_t address, uint8_t transfer_type, uint16_t max_packet);
// Closes every endpoint but EP0 (deconfiguration); their armed transfers are dropped.
void dcd_edpt_close_all();
// Arms one transfer: IN sends `length` bytes (0: one zero-length packet) in max-packet pieces;
// OUT receives up to `length` bytes and ends at a short packet. `buffer` stays the caller's until
// the transfer-complete event. False if the endpoint is not open or already busy.
bool dcd_edpt_xfer(uint8_t address, uint8_t* buffer, uint16_t length);
// Answers the endpoint's tokens with STALL until cleared; an armed transfer stays armed. On EP0,
// the next SETUP clears it.
void dcd_edpt_stall(uint8_t address);
// Stops stalling and resets the data toggle to DATA0 (also when the endpoint was not stalled).
void dcd_edpt_clear_stall(uint8_t address);

enum class DcdEventType : uint8_t {
  bus_reset,       // the driver has already set address 0 and closed every endpoint but EP0
  setup_received,  // setup holds the 8 bytes; any EP0 transfer was dropped and EP0's stall cleared
  xfer_complete,   // endpoint's transfer ended; length: bytes moved
};

struct DcdEvent {
  DcdEventType type;
  uint8_t endpoint;
  uint16_t length;
  uint8_t setup[kSetupBytes];
};

// The stack's one entry point for everything the controller reports. Not reentrant.
void usbd_event(const DcdEvent& event);

}  // namespace radbake::fw::usb
