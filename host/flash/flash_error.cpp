#include "flash/flash_error.h"

#include <cstdio>

namespace radbake::flash {

std::string hex(std::uint32_t v) {
  char text[16];
  std::snprintf(text, sizeof text, "0x%08x", v);
  return text;
}

std::string_view flash_error_name(FlashError::Kind kind) {
  switch (kind) {
    case FlashError::Kind::bad_image: return "bad_image";
    case FlashError::Kind::no_device: return "no_device";
    case FlashError::Kind::several_devices: return "several_devices";
    case FlashError::Kind::permission: return "permission";
    case FlashError::Kind::command_failed: return "command_failed";
    case FlashError::Kind::verify_mismatch: return "verify_mismatch";
    case FlashError::Kind::device_gone: return "device_gone";
    case FlashError::Kind::timeout: return "timeout";
    case FlashError::Kind::wrong_build: return "wrong_build";
    case FlashError::Kind::io: return "io";
  }
  return "error";
}

}  // namespace radbake::flash
