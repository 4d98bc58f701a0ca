// The capacity rule's pure core (target/remote_solve.h): the most patches an arena holds, and the
// refusal's figures, against the 16k profile's figures in docs/stability.md (280 RGB patches need
// 12320 bytes streaming; the arena is 12288).
#include <gtest/gtest.h>

#include "target/remote_solve.h"

namespace radbake {
namespace {

protocol::HelloReply target_of(std::uint32_t arena_bytes) {
  protocol::HelloReply hello{};
  hello.arena_bytes = arena_bytes;
  hello.max_channels = 3;
  hello.max_payload = 4096;  // the emulator's: payload size is not what these tests are about
  return hello;
}

TEST(SceneCapacity, TheMostPatchesAnArenaHolds) {
  EXPECT_EQ(largest_scene(12288, 3, TargetMode::automatic), 279);
  EXPECT_EQ(largest_scene(12288, 3, TargetMode::streaming), 279);
  EXPECT_EQ(largest_scene(12320, 3, TargetMode::automatic), 280);  // exactly 280's need
  EXPECT_EQ(largest_scene(0, 3, TargetMode::automatic), 0);
  // Resident also holds the matrix: fewer. The most it takes does fit, one more does not.
  const std::uint16_t resident = largest_scene(12288, 3, TargetMode::resident);
  EXPECT_LT(resident, 279);
  EXPECT_EQ(choose_mode(target_of(12288), resident, 3, TargetMode::resident), protocol::SolveMode::resident);
  EXPECT_THROW(choose_mode(target_of(12288), resident + 1u, 3, TargetMode::resident), CapacityError);
}

TEST(SceneCapacity, TheRefusalCarriesTheNeedTheArenaAndTheMostThatFits) {
  try {
    choose_mode(target_of(12288), 280, 3, TargetMode::automatic);
    FAIL() << "280 RGB patches accepted by 12288 bytes";
  } catch (const CapacityError& e) {
    EXPECT_EQ(e.needed_bytes, 12320u);
    EXPECT_EQ(e.arena_bytes, 12288u);
    EXPECT_EQ(e.largest_fit, 279);
    EXPECT_STREQ(e.what(),
                 "a scene of 280 patches and 3 channels needs 12320 bytes even streaming; target '' has 12288; the most it takes "
                 "is 279 patches");
  }
  // Past what a target addresses (a u16 count): refused without a byte count.
  try {
    choose_mode(target_of(240 * 1024), 70000, 1, TargetMode::automatic);
    FAIL() << "70000 patches accepted";
  } catch (const CapacityError& e) {
    EXPECT_EQ(e.needed_bytes, 0u);
    EXPECT_NE(std::string(e.what()).find("is more than the 65535 patches a target addresses"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace radbake
