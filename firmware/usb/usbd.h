// The USB device stack: enumeration and the standard requests on EP0, the configuration's
// endpoints handed to the class drivers (vendor_class.h: bulk; hid_class.h: HID reports).
//
// A board calls usbd_init once with its identity, then lets its controller driver (dcd.h) deliver
// events to usbd_event; the session reads and writes bytes through the class drivers' queues.
// No heap: every buffer is static, sized in usb_config.h.
#pragma once

#include <stdint.h>

#include "usb/descriptors.h"

namespace radbake::fw::usb {

// Initialises the controller (dcd_init), forgets any previous state and connects to the bus.
// `identity` (and the strings and id it points to) must outlive the stack.
void usbd_init(const UsbIdentity& identity);

// SET_CONFIGURATION(1) has been accepted and no bus reset or SET_CONFIGURATION(0) followed.
bool usbd_configured();

// The address the last SET_ADDRESS asked for, once its status stage completed.
uint8_t usbd_address();

}  // namespace radbake::fw::usb
