// Writing an image into the flash through the boot ROM, as picotool's load with verify does:
// exclusive access, exit XIP, erase, write, read back and compare, reboot.
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <string_view>

#include "flash/picoboot_client.h"

namespace radbake::flash {

// Called as the work goes: the phase ("erase", "write", "verify") and its bytes done of total.
using FlashProgress = std::function<void(std::string_view phase, std::size_t done, std::size_t total)>;

// `image` goes to `address` (a sector boundary in flash), padded with 0xFF to whole sectors.
// A failure once the first sector is erased says so in its message: the board's flash is then
// partly written, and it stays in BOOTSEL for another attempt (the ROM boots nothing broken
// only if boot2's CRC fails, so say it plainly rather than rely on that).
void flash_image(PicobootClient& client, std::uint32_t address, std::span<const std::uint8_t> image,
                 const FlashProgress& progress);

}  // namespace radbake::flash
