// A model of the RP2040 boot ROM's PICOBOOT interface behind the client's link seam (no libusb):
// it parses each 32-byte command as the ROM does, checks its arguments (magic, command size,
// transfer length, sector and page alignment, flash range), erases and programs a flash array
// as NOR flash behaves (erase sets 0xFF, programming can only clear bits), stalls a refused
// command until INTERFACE_RESET and answers GET_COMMAND_STATUS. Faults to inject: a byte that
// programs wrong, a device that leaves the bus after some writes, an address range it refuses.
// Two users: tests/flash drives it directly as the client's link, and the emulator board serves it
// over usb-redir as the boot ROM's USB device (boards/emulator/bootrom_usbredir.h), so one model
// stands behind both the unit tests and `radbake flash` in the Linux guest.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "flash/picoboot_commands.h"
#include "flash/picoboot_link.h"

namespace radbake::flash {

class PicobootModel : public PicobootLink {
 public:
  static constexpr std::uint32_t kFlashBytes = 2u << 20;  // the Pico's 2 MiB

  PicobootModel() : flash(kFlashBytes, 0xA5) {}  // not erased: a write without an erase shows

  LinkResult bulk_out(std::span<const std::uint8_t> bytes) override;
  LinkResult bulk_in(std::span<std::uint8_t> into, std::size_t& received) override;
  std::optional<std::array<std::uint8_t, picoboot::kStatusBytes>> command_status() override;
  LinkResult interface_reset() override;
  // The bytes a READ's data phase still has to send (0 outside one): a USB device sends them as
  // one transfer of several packets, where bulk_in hands out one packet per call.
  std::size_t in_data_left() const { return phase_ == Phase::data_in ? length_ - data_.size() : 0; }

  // State, as a test reads it.
  std::vector<std::uint8_t> flash;
  std::vector<picoboot::CommandId> commands;  // every command accepted, in order
  std::vector<std::uint32_t> tokens;
  bool exclusive = false, xip_exited = false, rebooted = false;
  std::uint32_t reboot_delay_ms = 0;
  int status_requests = 0, interface_resets = 0;

  // Faults.
  std::optional<std::uint32_t> corrupt_address;  // this flash byte programs with bit 0 stuck at 0
  std::optional<int> vanish_after_writes;        // gone once this many WRITE commands were acknowledged
  std::optional<std::uint32_t> refuse_from;      // erase or write at or above this: INVALID_ADDRESS

 private:
  enum class Phase { command, data_out, data_in, ack_in, ack_out, stalled };
  LinkResult refuse(picoboot::Status status);
  LinkResult refuse_after_command(picoboot::Status status);
  void execute_out();
  bool gone() const { return vanish_after_writes && writes_done_ >= *vanish_after_writes; }

  Phase phase_ = Phase::command;
  std::uint32_t token_ = 0, status_ = 0;
  std::uint8_t command_id_ = 0;
  std::uint32_t address_ = 0, length_ = 0;
  std::vector<std::uint8_t> data_;
  int writes_done_ = 0;
};

}  // namespace radbake::flash
