// An RP2040 UF2 read into the flash bytes it carries, checked as cmake/uf2_check.py checks the
// images the build makes (the same rules, so a file the build accepts is one `radbake flash`
// accepts): every block's magics, the RP2040 family, 256-byte payloads, blocks 0..n-1 of n,
// addresses contiguous from the start of flash, boot2's CRC, a vector table boot2 can enter.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace radbake::flash {

struct FlashImage {
  std::uint32_t address = 0;              // where the bytes go: the start of flash
  std::vector<std::uint8_t> bytes;        // whole 256-byte pages
  std::optional<std::uint32_t> build_id;  // the image's build id record (radbake/build_id_record.h), if it has one
};

// Throws FlashError(bad_image) naming `name` and the block at fault.
FlashImage parse_uf2(std::span<const std::uint8_t> file, const std::string& name);
FlashImage read_uf2(const std::string& path);

// The one build id record in `bytes` (4-byte aligned); nullopt for none, or several that differ.
std::optional<std::uint32_t> find_build_id(std::span<const std::uint8_t> bytes);

}  // namespace radbake::flash
