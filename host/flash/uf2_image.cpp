#include "flash/uf2_image.h"

#include <fstream>
#include <iterator>

#include "flash/flash_error.h"
#include "flash/picoboot_commands.h"
#include "radbake/build_id_record.h"

namespace radbake::flash {
namespace {

constexpr std::uint32_t kMagicStart0 = 0x0A324655, kMagicStart1 = 0x9E5D5157, kMagicEnd = 0x0AB16F30;
constexpr std::uint32_t kFlagFamilyId = 0x00002000, kFamilyRp2040 = 0xE48BFF56;
constexpr std::size_t kBlockBytes = 512, kPayloadBytes = 256;
constexpr std::size_t kBoot2Bytes = 256, kBoot2CodeBytes = 252;
constexpr std::uint32_t kSramStart = 0x20000000, kSramEnd = 0x20042000;

std::uint32_t word(std::span<const std::uint8_t> b, std::size_t at) {
  return static_cast<std::uint32_t>(b[at]) | static_cast<std::uint32_t>(b[at + 1]) << 8 |
         static_cast<std::uint32_t>(b[at + 2]) << 16 | static_cast<std::uint32_t>(b[at + 3]) << 24;
}

// boot2's checksum, as the boot ROM computes it (CRC-32/MPEG-2).
std::uint32_t crc32_mpeg2(std::span<const std::uint8_t> data) {
  std::uint32_t crc = 0xFFFFFFFF;
  for (std::uint8_t byte : data) {
    crc ^= static_cast<std::uint32_t>(byte) << 24;
    for (int k = 0; k < 8; ++k) crc = (crc & 0x80000000u) ? (crc << 1) ^ 0x04C11DB7u : crc << 1;
  }
  return crc;
}

[[noreturn]] void bad(const std::string& name, const std::string& what) {
  throw FlashError(FlashError::Kind::bad_image, name + ": " + what);
}

}  // namespace

FlashImage parse_uf2(std::span<const std::uint8_t> file, const std::string& name) {
  if (file.empty() || file.size() % kBlockBytes != 0)
    bad(name, std::to_string(file.size()) + " bytes is not a whole number of 512-byte UF2 blocks");
  const std::size_t count = file.size() / kBlockBytes;
  FlashImage image;
  image.address = picoboot::kFlashBase;
  image.bytes.reserve(count * kPayloadBytes);
  for (std::size_t k = 0; k < count; ++k) {
    const auto b = file.subspan(k * kBlockBytes, kBlockBytes);
    const std::string block = "block " + std::to_string(k);
    if (word(b, 0) != kMagicStart0 || word(b, 4) != kMagicStart1 || word(b, kBlockBytes - 4) != kMagicEnd)
      bad(name, block + ": bad magic numbers");
    if (word(b, 8) != kFlagFamilyId || word(b, 28) != kFamilyRp2040)
      bad(name, block + ": flags " + hex(word(b, 8)) + ", family " + hex(word(b, 28)) + "; want the RP2040 family id");
    if (word(b, 16) != kPayloadBytes) bad(name, block + ": payload of " + std::to_string(word(b, 16)) + " bytes, want 256");
    if (word(b, 20) != k || word(b, 24) != count)
      bad(name, block + ": numbered " + std::to_string(word(b, 20)) + " of " + std::to_string(word(b, 24)) + ", want " +
                    std::to_string(k) + " of " + std::to_string(count));
    if (word(b, 12) != picoboot::kFlashBase + k * kPayloadBytes)
      bad(name, block + ": address " + hex(word(b, 12)) + " breaks the contiguous run from " + hex(picoboot::kFlashBase));
    image.bytes.insert(image.bytes.end(), b.begin() + 32, b.begin() + 32 + kPayloadBytes);
  }
  const std::span<const std::uint8_t> flash(image.bytes);
  if (flash.size() < kBoot2Bytes + 8) bad(name, "no vector table after boot2");
  const std::uint32_t stored = word(flash, kBoot2CodeBytes), computed = crc32_mpeg2(flash.first(kBoot2CodeBytes));
  if (stored != computed)
    bad(name, "boot2 CRC " + hex(stored) + " stored, " + hex(computed) + " computed: the boot ROM would not boot it");
  const std::uint32_t stack = word(flash, kBoot2Bytes), reset = word(flash, kBoot2Bytes + 4);
  if (!(kSramStart < stack && stack <= kSramEnd) || stack % 8 != 0)
    bad(name, "vector table: initial stack pointer " + hex(stack) + " is not an 8-byte aligned SRAM address");
  const std::uint32_t vectors = picoboot::kFlashBase + kBoot2Bytes,
                      end = picoboot::kFlashBase + static_cast<std::uint32_t>(flash.size());
  if ((reset & 1) == 0 || reset - 1 < vectors || reset - 1 >= end)
    bad(name, "vector table: reset handler " + hex(reset) + " is not a Thumb address inside the image");
  image.build_id = find_build_id(flash);
  return image;
}

FlashImage read_uf2(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) bad(path, "cannot be read");
  const std::vector<std::uint8_t> file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return parse_uf2(file, path);
}

std::optional<std::uint32_t> find_build_id(std::span<const std::uint8_t> bytes) {
  std::optional<std::uint32_t> found;
  for (std::size_t at = 0; at + sizeof(BuildIdRecord) <= bytes.size(); at += 4) {
    if (word(bytes, at) != kBuildIdMagicStart || word(bytes, at + 12) != kBuildIdMagicEnd) continue;
    const std::uint32_t id = word(bytes, at + 4);
    if (word(bytes, at + 8) != ~id) continue;
    if (found && *found != id) return std::nullopt;  // two different ids: neither can be trusted
    found = id;
  }
  return found;
}

}  // namespace radbake::flash
