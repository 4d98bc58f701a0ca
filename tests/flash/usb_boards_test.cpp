// Choosing the board to flash: by serial, the only one, or a named error.
#include <gtest/gtest.h>

#include <string>

#include "flash/flash_error.h"
#include "flash/usb_boards.h"
#include "transport/usb_errors.h"

namespace radbake::flash {
namespace {

FlashError choice_error(const std::vector<UsbBoard>& boards, const std::optional<std::string>& serial) {
  try {
    choose_board(boards, serial, "board in BOOTSEL");
  } catch (const FlashError& e) {
    return e;
  }
  ADD_FAILURE() << "a board was chosen";
  return FlashError(FlashError::Kind::io, "");
}

const UsbBoard kA{"E6614103E7452D2F", "bus 001 address 004", true, ""};
const UsbBoard kB{"E66141040396412A", "bus 001 address 007", true, ""};

TEST(ChooseBoard, TheOnlyOneOrTheOneWithTheSerial) {
  EXPECT_EQ(choose_board({kA}, std::nullopt, "board").serial, kA.serial);
  EXPECT_EQ(choose_board({kA, kB}, kB.serial, "board").path, kB.path);
}

TEST(ChooseBoard, NamedErrors) {
  EXPECT_EQ(choice_error({}, std::nullopt).kind(), FlashError::Kind::no_device);
  const FlashError several = choice_error({kA, kB}, std::nullopt);
  EXPECT_EQ(several.kind(), FlashError::Kind::several_devices);
  EXPECT_NE(std::string(several.what()).find("E6614103E7452D2F, E66141040396412A"), std::string::npos) << several.what();
  EXPECT_NE(std::string(several.what()).find("--serial"), std::string::npos);
  const FlashError missing = choice_error({kA}, std::string("0000"));
  EXPECT_EQ(missing.kind(), FlashError::Kind::no_device);
  EXPECT_NE(std::string(missing.what()).find("attached: E6614103E7452D2F"), std::string::npos) << missing.what();
  const UsbBoard denied{"", "bus 001 address 009", false, std::string(usb_permission_hint)};
  const FlashError permission = choice_error({denied}, std::nullopt);
  EXPECT_EQ(permission.kind(), FlashError::Kind::permission);
  EXPECT_NE(std::string(permission.what()).find("60-radbake.rules"), std::string::npos) << permission.what();
}

}  // namespace
}  // namespace radbake::flash
