#include "flash/flash_image.h"

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "flash/flash_error.h"

namespace radbake::flash {
namespace {

using picoboot::kSectorBytes;

}  // namespace

void flash_image(PicobootClient& client, std::uint32_t address, std::span<const std::uint8_t> image,
                 const FlashProgress& progress) {
  if (address % kSectorBytes != 0 || address < picoboot::kFlashBase || image.empty())
    throw FlashError(FlashError::Kind::bad_image, "the image must start on a flash sector and hold bytes");
  std::vector<std::uint8_t> padded(image.begin(), image.end());
  padded.resize((padded.size() + kSectorBytes - 1) / kSectorBytes * kSectorBytes, 0xFF);
  const std::size_t total = padded.size();
  const auto report = [&](std::string_view phase, std::size_t done) {
    if (progress) progress(phase, done, total);
  };

  client.exclusive_access(true);
  client.exit_xip();
  try {
    for (std::size_t at = 0; at < total; at += kSectorBytes) {
      client.flash_erase(address + static_cast<std::uint32_t>(at), kSectorBytes);
      report("erase", at + kSectorBytes);
    }
    for (std::size_t at = 0; at < total; at += kSectorBytes) {
      client.write(address + static_cast<std::uint32_t>(at), std::span(padded).subspan(at, kSectorBytes));
      report("write", at + kSectorBytes);
    }
    for (std::size_t at = 0; at < total; at += kSectorBytes) {
      const std::uint32_t sector = address + static_cast<std::uint32_t>(at);
      const std::vector<std::uint8_t> back = client.read(sector, kSectorBytes);
      const auto [mine, theirs] = std::mismatch(padded.begin() + static_cast<std::ptrdiff_t>(at),
                                                padded.begin() + static_cast<std::ptrdiff_t>(at + kSectorBytes), back.begin());
      if (theirs != back.end()) {
        const auto offset = static_cast<std::uint32_t>(theirs - back.begin());
        char detail[96];
        std::snprintf(detail, sizeof detail, ": wrote 0x%02x, read back 0x%02x", *mine, *theirs);
        throw FlashError(FlashError::Kind::verify_mismatch, "verify: flash at " + hex(sector + offset) + detail);
      }
      report("verify", at + kSectorBytes);
    }
  } catch (const FlashError& e) {
    throw FlashError(e.kind(), std::string(e.what()) +
                                   "; the board's flash is partly written: it will not run radbake until flashed again "
                                   "(put it in BOOTSEL: hold the button while plugging it in)");
  }
  client.reboot(500);
}

}  // namespace radbake::flash
