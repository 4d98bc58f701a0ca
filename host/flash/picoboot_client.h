// PICOBOOT commands run over a PicobootLink: each sends the command, its data, takes the
// acknowledgement, and turns any failure into a FlashError naming the command and its address.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "flash/picoboot_link.h"

namespace radbake::flash {

class PicobootClient {
 public:
  explicit PicobootClient(PicobootLink& link) : link_(link) {}
  void exclusive_access(bool exclusive);
  void exit_xip();
  void flash_erase(std::uint32_t address, std::uint32_t bytes);            // whole sectors
  void write(std::uint32_t address, std::span<const std::uint8_t> bytes);  // whole pages, erased first
  std::vector<std::uint8_t> read(std::uint32_t address, std::uint32_t bytes);
  void reboot(std::uint32_t delay_ms);  // boot from flash after delay_ms; the device then leaves the bus

 private:
  void run(const picoboot::Command& command, std::uint32_t address, std::span<const std::uint8_t> out,
           std::span<std::uint8_t> in);
  [[noreturn]] void fail(const picoboot::Command& command, std::uint32_t address, LinkResult result, const char* stage);
  PicobootLink& link_;
  std::uint32_t token_ = 1;
};

}  // namespace radbake::flash
