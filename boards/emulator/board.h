// The emulator board: the firmware built as a host program. Its memory is a static arena as on
// any board; the profile chosen at launch uses part of it to mimic a real target's RAM.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "version.h"  // the firmware version every board reports

namespace radbake::emulator {

inline constexpr const char* kTargetName = "emulator";

// The largest arena any profile uses, and the largest payload of one frame.
inline constexpr size_t kArenaBytesMax = 240 * 1024;
inline constexpr uint16_t kMaxPayload = 4096;

struct Profile {
  const char* name;
  size_t arena_bytes;    // RAM left for patches and matrix once stack, buffers and code data are paid
  uint16_t max_payload;  // frame payload the board's buffers allow
};

// Mimics of real targets: a Cortex-M0 with 16 KiB (streaming only for all but tiny scenes), a
// Cortex-M3 with 64 KiB, an RP2040 with 264 KiB.
inline constexpr Profile kProfiles[] = {
    {"16k", 12 * 1024, 512},
    {"64k", 56 * 1024, 1024},
    {"264k", 240 * 1024, 4096},
};

}  // namespace radbake::emulator
