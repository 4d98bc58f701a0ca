// The firmware's version, one for every board: HELLO reports it beside the board's name and build
// id (the commit), so a host can say which firmware it talks to.
#pragma once

#include <stdint.h>

namespace radbake::fw {

inline constexpr uint8_t kFirmwareMajor = 0, kFirmwareMinor = 1, kFirmwarePatch = 0;

}  // namespace radbake::fw
