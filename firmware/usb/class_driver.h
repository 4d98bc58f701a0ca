// How the stack and its class drivers call each other: the stack tells each driver about bus
// resets, the configuration and completed transfers on its endpoints, and passes it the class
// requests addressed to its interface; drivers start transfers through usbd_xfer.
// Internal to firmware/usb.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "usb/usb_spec.h"

namespace radbake::fw::usb {

// What a request handler decided: stall it, or accept it with `length` bytes for an IN data stage.
struct ControlAnswer {
  bool accepted;
  uint16_t length;
};
inline constexpr ControlAnswer kStall{false, 0};

// Starts a transfer on a data endpoint of the current configuration; false when not configured
// or the controller refused.
bool usbd_xfer(uint8_t endpoint, uint8_t* buffer, uint16_t length);

// Vendor (bulk) driver.
void vendor_reset();  // bus reset or deconfiguration: queues emptied, nothing in flight
void vendor_open();   // configured: arm OUT, send what is queued
void vendor_xfer_done(uint8_t endpoint, uint16_t length);

// HID driver.
void hid_reset();
void hid_open();
void hid_xfer_done(uint8_t endpoint, uint16_t length);
// A class request to the HID interface; an IN answer goes into buffer.
ControlAnswer hid_control_request(const SetupPacket& setup, uint8_t* buffer, size_t capacity);

// Reset interface driver (reset_interface.h): a class request to it, accepted with no data; an
// accepted reboot waits for reset_status_done, which the stack calls when the request's status
// stage completed. reset_cancel forgets it (a new SETUP or a bus reset came first).
ControlAnswer reset_control_request(const SetupPacket& setup);
void reset_status_done();
void reset_cancel();

}  // namespace radbake::fw::usb
