// A board in BOOTSEL, its PICOBOOT interface claimed over libusb, as the client's link.
#pragma once

#include <memory>
#include <string>

#include "flash/picoboot_link.h"

namespace radbake::flash {

// Opens the boot ROM device with `serial` and claims its PICOBOOT interface (class 0xFF,
// subclass 0, protocol 0, a bulk pair), resetting it first as picotool does.
// FlashError no_device, permission or io.
std::unique_ptr<PicobootLink> open_picoboot(const std::string& serial);

}  // namespace radbake::flash
