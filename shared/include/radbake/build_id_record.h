// A record each flash image carries naming its build id (the RADBAKE_BUILD_ID its HELLO reports),
// so a host holding only the image (`radbake flash`, host/flash/uf2_image.h) can say which
// firmware it is and check the board runs it after flashing. Four little-endian words, 4-byte
// aligned, found by scanning: two fixed magic words around the id and its complement, so a
// stray match in code or data is as good as impossible.
#pragma once

#include <stdint.h>

namespace radbake {

struct BuildIdRecord {
  uint32_t magic_start;
  uint32_t build_id;
  uint32_t build_id_complement;
  uint32_t magic_end;
};

inline constexpr uint32_t kBuildIdMagicStart = 0x44494252u;  // "RBID"
inline constexpr uint32_t kBuildIdMagicEnd = 0x52424944u;

constexpr BuildIdRecord build_id_record(uint32_t build_id) { return {kBuildIdMagicStart, build_id, ~build_id, kBuildIdMagicEnd}; }

}  // namespace radbake
