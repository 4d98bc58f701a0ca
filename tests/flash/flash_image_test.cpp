// The flash sequence against the PICOBOOT model: what it writes, in which order, and each way it
// fails, named, with the board's state said.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "flash/flash_error.h"
#include "flash/flash_image.h"
#include "flash/picoboot_model.h"

namespace radbake::flash::test {
namespace {

using picoboot::CommandId;
using Bytes = std::vector<std::uint8_t>;

// 2.5 sectors of a pattern that is neither 0xFF nor the model's unerased 0xA5.
Bytes image_of(std::size_t bytes) {
  Bytes out(bytes);
  for (std::size_t k = 0; k < bytes; ++k) out[k] = static_cast<std::uint8_t>(k * 7 + 3);
  return out;
}

struct Flashing : ::testing::Test {
  PicobootModel device;
  PicobootClient client{device};
  Bytes image = image_of(10 * 1024);

  FlashError flash_expecting_error() {
    try {
      flash_image(client, picoboot::kFlashBase, image, {});
    } catch (const FlashError& e) {
      return e;
    }
    ADD_FAILURE() << "flash_image did not fail";
    return FlashError(FlashError::Kind::io, "");
  }
};

TEST_F(Flashing, WritesTheImagePaddedToSectorsThenReboots) {
  std::vector<std::string> phases;
  std::size_t last_total = 0;
  flash_image(client, picoboot::kFlashBase, image, [&](std::string_view phase, std::size_t done, std::size_t total) {
    if (done == total) phases.emplace_back(phase);
    last_total = total;
  });
  EXPECT_TRUE(std::equal(image.begin(), image.end(), device.flash.begin()));
  EXPECT_TRUE(std::all_of(device.flash.begin() + 10 * 1024, device.flash.begin() + 12 * 1024, [](auto b) { return b == 0xFF; }))
      << "the last sector's tail is erased";
  EXPECT_EQ(device.flash[12 * 1024], 0xA5) << "nothing past the image's sectors is touched";
  EXPECT_EQ(last_total, 12u * 1024);
  EXPECT_EQ(phases, (std::vector<std::string>{"erase", "write", "verify"}));
  const std::vector<CommandId> expected = {CommandId::exclusive_access,
                                           CommandId::exit_xip,
                                           CommandId::flash_erase,
                                           CommandId::flash_erase,
                                           CommandId::flash_erase,
                                           CommandId::write,
                                           CommandId::write,
                                           CommandId::write,
                                           CommandId::read,
                                           CommandId::read,
                                           CommandId::read,
                                           CommandId::reboot};
  EXPECT_EQ(device.commands, expected);
  EXPECT_TRUE(device.exclusive);
  EXPECT_TRUE(device.rebooted);
  EXPECT_EQ(device.reboot_delay_ms, 500u);
  for (std::size_t k = 1; k < device.tokens.size(); ++k)
    EXPECT_GT(device.tokens[k], device.tokens[k - 1]) << "a fresh token each";
  EXPECT_EQ(device.status_requests, 0);
}

TEST_F(Flashing, ARefusedCommandIsNamedWithTheStatusTheDeviceGives) {
  device.refuse_from = picoboot::kFlashBase + 8 * 1024;  // the third sector's erase
  const FlashError e = flash_expecting_error();
  EXPECT_EQ(e.kind(), FlashError::Kind::command_failed);
  const std::string what = e.what();
  EXPECT_NE(what.find("FLASH_ERASE at 0x10002000"), std::string::npos) << what;
  EXPECT_NE(what.find("INVALID_ADDRESS"), std::string::npos) << what;
  EXPECT_NE(what.find("partly written"), std::string::npos) << what;
  EXPECT_EQ(device.status_requests, 1) << "the status was asked for";
  EXPECT_EQ(device.interface_resets, 1) << "and the interface reset after it";
  EXPECT_FALSE(device.rebooted) << "a half-written board is left in BOOTSEL";
}

TEST_F(Flashing, AMisalignedCommandIsRefusedAsTheRomRefusesIt) {
  try {
    client.flash_erase(picoboot::kFlashBase + 256, picoboot::kSectorBytes);
    FAIL() << "not refused";
  } catch (const FlashError& e) {
    EXPECT_EQ(e.kind(), FlashError::Kind::command_failed);
    EXPECT_NE(std::string(e.what()).find("BAD_ALIGNMENT"), std::string::npos) << e.what();
  }
  // The interface works again after the reset.
  client.flash_erase(picoboot::kFlashBase, picoboot::kSectorBytes);
  EXPECT_EQ(device.flash[0], 0xFF);
}

TEST_F(Flashing, AVerifyMismatchNamesTheAddressAndBothBytes) {
  device.corrupt_address = picoboot::kFlashBase + 5000;
  const FlashError e = flash_expecting_error();
  EXPECT_EQ(e.kind(), FlashError::Kind::verify_mismatch);
  const std::string what = e.what();
  char expected[96];
  std::snprintf(expected, sizeof expected, "flash at 0x10001388: wrote 0x%02x, read back 0x%02x", image[5000],
                image[5000] & 0xFE);
  EXPECT_NE(what.find(expected), std::string::npos) << what;
  EXPECT_NE(what.find("partly written"), std::string::npos) << what;
  EXPECT_FALSE(device.rebooted);
}

TEST_F(Flashing, ADeviceThatVanishesMidWriteIsNamedAsGone) {
  device.vanish_after_writes = 1;
  const FlashError e = flash_expecting_error();
  EXPECT_EQ(e.kind(), FlashError::Kind::device_gone);
  const std::string what = e.what();
  EXPECT_NE(what.find("WRITE at 0x10001000"), std::string::npos) << what;
  EXPECT_NE(what.find("left the bus"), std::string::npos) << what;
  EXPECT_NE(what.find("partly written"), std::string::npos) << what;
}

TEST_F(Flashing, AFailureBeforeAnyEraseDoesNotClaimTheFlashIsTouched) {
  device.vanish_after_writes = 0;  // gone from the start
  const FlashError e = flash_expecting_error();
  EXPECT_EQ(e.kind(), FlashError::Kind::device_gone);
  EXPECT_EQ(std::string(e.what()).find("partly written"), std::string::npos) << e.what();
}

TEST_F(Flashing, RefusesAnImageOffASectorBoundary) {
  EXPECT_THROW(flash_image(client, picoboot::kFlashBase + 256, image, {}), FlashError);
  EXPECT_TRUE(device.commands.empty());
}

}  // namespace
}  // namespace radbake::flash::test
