// The emulator board's boot ROM: what an RP2040 becomes after the reset interface's BOOTSEL
// request, as a USB device served over usb-redir: 2e8a:0003 with the PICOBOOT vendor interface,
// whose commands the boot ROM model answers (host/flash/picoboot_model.h, the same model the
// flash tests drive), so `radbake flash` in a Linux guest writes into the model's flash through a
// real kernel and libusb.
//
// A small usb-redir device of its own rather than the firmware's USB stack behind the dcd: the
// stack serves radbake's one fixed set of descriptors and classes (firmware/usb), and teaching
// it a second device would grow firmware code for the sake of a test double; the boot ROM is
// not firmware of ours. What is modelled: the device, configuration and string descriptors, the
// interface's bulk endpoints and its two control requests (INTERFACE_RESET, GET_COMMAND_STATUS),
// CLEAR_FEATURE(ENDPOINT_HALT); not the ROM's mass-storage drive (no second interface).
#pragma once

#include <string>

#include "flash/picoboot_model.h"

namespace radbake::emulator {

enum class BootromExit {
  rebooted,   // REBOOT was acknowledged and its delay has passed: boot what the flash holds
  vanished,   // the model left the bus (a fault it was given): the device is gone mid-command
  unplugged,  // the peer hung up, or the stream broke (the reason is on stderr)
};

// Serves `model` as the boot ROM's device on `fd` (a connected stream socket) with `serial` as
// its serial number until one of BootromExit happens; `fd` stays open (the caller closes it:
// the device leaves the bus).
BootromExit serve_bootrom(int fd, flash::PicobootModel& model, const std::string& serial);

}  // namespace radbake::emulator
