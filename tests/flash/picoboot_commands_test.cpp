// The PICOBOOT command layout, byte for byte as RP2040 datasheet 2.8.5 gives it (written out
// here by hand, not from the code under test): magic, token, id, args size, two reserved bytes,
// transfer length, 16 bytes of arguments.
#include <gtest/gtest.h>

#include <vector>

#include "flash/picoboot_commands.h"

namespace radbake::flash::picoboot {
namespace {

using Bytes = std::vector<std::uint8_t>;
Bytes bytes_of(const std::array<std::uint8_t, kCommandBytes>& a) { return Bytes(a.begin(), a.end()); }

TEST(PicobootCommands, ExclusiveAccess) {
  EXPECT_EQ(bytes_of(encode(exclusive_access(true), 0x01020304)),
            (Bytes{0x0B, 0xD1, 0x1F, 0x43, 0x04, 0x03, 0x02, 0x01, 0x01, 0x01, 0, 0, 0, 0, 0, 0,
                   0x01, 0,    0,    0,    0,    0,    0,    0,    0,    0,    0, 0, 0, 0, 0, 0}));
  EXPECT_EQ(encode(exclusive_access(false), 1)[16], 0);
}

TEST(PicobootCommands, EraseWriteAndReadCarryARange) {
  EXPECT_EQ(bytes_of(encode(flash_erase(0x10001000, 0x2000), 7)),
            (Bytes{0x0B, 0xD1, 0x1F, 0x43, 7,    0,    0, 0, 0x03, 8, 0, 0, 0, 0, 0, 0,  // no data phase
                   0x00, 0x10, 0x00, 0x10, 0x00, 0x20, 0, 0, 0,    0, 0, 0, 0, 0, 0, 0}));
  EXPECT_EQ(bytes_of(encode(write(0x10000100, 0x100), 8)),
            (Bytes{0x0B, 0xD1, 0x1F, 0x43, 8,    0,    0, 0, 0x05, 8, 0, 0, 0x00, 0x01, 0, 0,  // 256 bytes OUT
                   0x00, 0x01, 0x00, 0x10, 0x00, 0x01, 0, 0, 0,    0, 0, 0, 0,    0,    0, 0}));
  EXPECT_EQ(bytes_of(encode(read(0x10000000, 0x1000), 9)),
            (Bytes{0x0B, 0xD1, 0x1F, 0x43, 9,    0,    0, 0, 0x84, 8, 0, 0, 0x00, 0x10, 0, 0,  // 4096 bytes IN
                   0x00, 0x00, 0x00, 0x10, 0x00, 0x10, 0, 0, 0,    0, 0, 0, 0,    0,    0, 0}));
  EXPECT_TRUE(has_in_data(CommandId::read));
  EXPECT_FALSE(has_in_data(CommandId::write));
}

TEST(PicobootCommands, ExitXipAndReboot) {
  EXPECT_EQ(bytes_of(encode(exit_xip(), 2)), (Bytes{0x0B, 0xD1, 0x1F, 0x43, 2, 0, 0, 0, 0x06, 0, 0, 0, 0, 0, 0, 0,
                                                    0,    0,    0,    0,    0, 0, 0, 0, 0,    0, 0, 0, 0, 0, 0, 0}));
  EXPECT_EQ(bytes_of(encode(reboot(0, kSramEnd, 500), 3)),
            (Bytes{0x0B, 0xD1, 0x1F, 0x43, 3,    0,    0,    0,    0x02, 12,   0, 0, 0, 0, 0, 0,  // pc 0: boot from flash
                   0,    0,    0,    0,    0x00, 0x20, 0x04, 0x20, 0xF4, 0x01, 0, 0, 0, 0, 0, 0}));
}

TEST(PicobootCommands, StatusDecodesAndNamesItsCode) {
  const Bytes status = {0x11, 0x22, 0x33, 0x44, 0x05, 0, 0, 0, 0x05, 0x01, 0, 0, 0, 0, 0, 0};
  const auto s = decode_status(status);
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->token, 0x44332211u);
  EXPECT_EQ(s->status, 5u);
  EXPECT_EQ(s->command_id, 0x05);
  EXPECT_TRUE(s->in_progress);
  EXPECT_EQ(status_name(s->status), "BAD_ALIGNMENT");
  EXPECT_EQ(status_name(4), "INVALID_ADDRESS");
  EXPECT_EQ(status_name(9), "unknown status");
  EXPECT_FALSE(decode_status(Bytes(15, 0)).has_value()) << "a short answer is not a status";
}

}  // namespace
}  // namespace radbake::flash::picoboot
