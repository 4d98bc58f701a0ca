// UF2 files read as the build's checker (cmake/uf2_check.py) reads them: a good one gives its
// flash bytes and build id; each broken copy is refused naming what and which block.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "flash/flash_error.h"
#include "flash/uf2_image.h"
#include "radbake/build_id_record.h"

namespace radbake::flash {
namespace {

using Bytes = std::vector<std::uint8_t>;

void put32(Bytes& b, std::size_t at, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) b[at + k] = static_cast<std::uint8_t>(v >> (8 * k));
}

// CRC-32/MPEG-2, written out again here (the check value of "123456789" is 0x0376E6E7).
std::uint32_t crc(const std::uint8_t* data, std::size_t n) {
  std::uint32_t c = 0xFFFFFFFF;
  for (std::size_t i = 0; i < n; ++i) {
    c ^= static_cast<std::uint32_t>(data[i]) << 24;
    for (int k = 0; k < 8; ++k) c = (c & 0x80000000u) ? (c << 1) ^ 0x04C11DB7u : c << 1;
  }
  return c;
}

// A 1 KiB flash image: boot2 with its CRC, a vector table, a build id record at 0x300.
Bytes flash_bytes(std::uint32_t build_id) {
  Bytes f(1024, 0);
  for (std::size_t k = 0; k < 252; ++k) f[k] = static_cast<std::uint8_t>(k);
  put32(f, 252, crc(f.data(), 252));
  put32(f, 256, 0x20042000);  // stack
  put32(f, 260, 0x10000201);  // reset handler, Thumb
  const BuildIdRecord r = build_id_record(build_id);
  std::memcpy(&f[0x300], &r, sizeof r);
  return f;
}

Bytes uf2_of(const Bytes& flash) {
  const std::size_t blocks = flash.size() / 256;
  Bytes out(blocks * 512, 0);
  for (std::size_t k = 0; k < blocks; ++k) {
    const std::size_t at = k * 512;
    put32(out, at, 0x0A324655);
    put32(out, at + 4, 0x9E5D5157);
    put32(out, at + 8, 0x00002000);
    put32(out, at + 12, static_cast<std::uint32_t>(0x10000000 + k * 256));
    put32(out, at + 16, 256);
    put32(out, at + 20, static_cast<std::uint32_t>(k));
    put32(out, at + 24, static_cast<std::uint32_t>(blocks));
    put32(out, at + 28, 0xE48BFF56);
    std::memcpy(&out[at + 32], &flash[k * 256], 256);
    put32(out, at + 508, 0x0AB16F30);
  }
  return out;
}

std::string refusal(const Bytes& file) {
  try {
    parse_uf2(file, "x.uf2");
  } catch (const FlashError& e) {
    EXPECT_EQ(e.kind(), FlashError::Kind::bad_image);
    return e.what();
  }
  return "accepted";
}

TEST(Uf2Image, CrcIsMpeg2) {
  const char* check = "123456789";
  EXPECT_EQ(crc(reinterpret_cast<const std::uint8_t*>(check), 9), 0x0376E6E7u);
}

TEST(Uf2Image, AGoodFileGivesItsBytesAndBuildId) {
  const Bytes flash = flash_bytes(0x1a5e509c);
  const FlashImage image = parse_uf2(uf2_of(flash), "x.uf2");
  EXPECT_EQ(image.address, 0x10000000u);
  EXPECT_EQ(image.bytes, flash);
  EXPECT_EQ(image.build_id, 0x1a5e509cu);
}

TEST(Uf2Image, BrokenCopiesAreRefusedNamingTheBlock) {
  const Bytes good = uf2_of(flash_bytes(1));
  Bytes b = good;
  b[512 + 0] ^= 1;
  EXPECT_EQ(refusal(b), "x.uf2: block 1: bad magic numbers");
  b = good;
  put32(b, 1024 + 28, 0x12345678);
  EXPECT_NE(refusal(b).find("block 2: flags 0x00002000, family 0x12345678"), std::string::npos);
  b = good;
  put32(b, 512 + 20, 3);
  EXPECT_EQ(refusal(b), "x.uf2: block 1: numbered 3 of 4, want 1 of 4");
  b = good;
  put32(b, 1536 + 12, 0x10000400);
  EXPECT_NE(refusal(b).find("block 3: address 0x10000400 breaks the contiguous run"), std::string::npos);
  b = good;
  b[32 + 3] ^= 0xFF;  // boot2's code
  EXPECT_NE(refusal(b).find("boot2 CRC"), std::string::npos);
  b = good;
  put32(b, 512 + 32 + 4, 0x10000200);  // the reset handler without the Thumb bit
  EXPECT_NE(refusal(b).find("reset handler 0x10000200"), std::string::npos);
  EXPECT_NE(refusal(Bytes(good.begin(), good.end() - 1)).find("not a whole number of 512-byte UF2 blocks"), std::string::npos);
  EXPECT_NE(refusal({}).find("not a whole number"), std::string::npos);
}

TEST(Uf2Image, BuildIdIsTheOneRecordOrNone) {
  Bytes f = flash_bytes(0xCAFE);
  EXPECT_EQ(find_build_id(f), 0xCAFEu);
  const BuildIdRecord same = build_id_record(0xCAFE), other = build_id_record(0xBEEF);
  std::memcpy(&f[0x380], &same, sizeof same);
  EXPECT_EQ(find_build_id(f), 0xCAFEu) << "two copies of one id agree";
  std::memcpy(&f[0x3C0], &other, sizeof other);
  EXPECT_EQ(find_build_id(f), std::nullopt) << "two ids: neither is trusted";
  Bytes g = flash_bytes(0xCAFE);
  g[0x300 + 8] ^= 1;  // the complement no longer matches
  EXPECT_EQ(find_build_id(g), std::nullopt);
}

}  // namespace
}  // namespace radbake::flash
