// The errors `radbake flash` ends with: each a kind with a name the CLI prints, and a message
// saying what happened, where, and what the board's flash holds now.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

namespace radbake::flash {

class FlashError : public std::runtime_error {
 public:
  enum class Kind {
    bad_image,        // the UF2 is not an RP2040 flash image
    no_device,        // nothing to flash: no radbake board, no board in BOOTSEL
    several_devices,  // more than one, and no --serial to choose
    permission,       // the account may not open the device (the udev rule)
    command_failed,   // the boot ROM refused a PICOBOOT command (its status code named)
    verify_mismatch,  // flash read back differs from the image
    device_gone,      // the device left the bus mid-command
    timeout,          // a device did not answer or did not appear in time
    wrong_build,      // flashed and verified, but the board reports another build id
    io,               // any other USB failure
  };
  FlashError(Kind kind, const std::string& message) : std::runtime_error(message), kind_(kind) {}
  Kind kind() const { return kind_; }

 private:
  Kind kind_;
};

// "0x10002000": an address or a word as the messages print it.
std::string hex(std::uint32_t v);

// "verify_mismatch", ...: what the CLI prints before the message.
std::string_view flash_error_name(FlashError::Kind kind);

}  // namespace radbake::flash
