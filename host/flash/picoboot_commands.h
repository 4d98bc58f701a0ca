// The boot ROM's PICOBOOT protocol (RP2040 datasheet 2.8.5): a 32-byte command on the vendor
// interface's bulk OUT endpoint, little-endian, then a data phase (bulk IN when the command id's
// top bit is set, bulk OUT otherwise) of dTransferLength bytes, then an acknowledgement: a
// zero-length transfer in the opposite direction (IN when there was no data phase). A refused
// command stalls the endpoints; GET_COMMAND_STATUS (a control request to the interface) says why.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

namespace radbake::flash::picoboot {

inline constexpr std::uint32_t kMagic = 0x431FD10Bu;
inline constexpr std::size_t kCommandBytes = 32, kArgsBytesMax = 16, kStatusBytes = 16;
// The interface: vendor class, subclass 0, protocol 0, a bulk OUT and a bulk IN endpoint.
inline constexpr std::uint8_t kInterfaceClass = 0xFF, kInterfaceSubclass = 0x00, kInterfaceProtocol = 0x00;
// Control requests to the interface (vendor type, interface recipient).
inline constexpr std::uint8_t kIfReset = 0x41;      // OUT, no data: unstall the endpoints, forget the command
inline constexpr std::uint8_t kIfCmdStatus = 0x42;  // IN, 16 bytes: the last command's status

// The flash as the boot ROM addresses it: erased by 4 KiB sector, written by 256-byte page.
inline constexpr std::uint32_t kFlashBase = 0x10000000u, kSectorBytes = 4096, kPageBytes = 256;
// SRAM's end, the stack pointer picotool passes REBOOT (unused when the PC is 0: boot normally).
inline constexpr std::uint32_t kSramEnd = 0x20042000u;

enum class CommandId : std::uint8_t {
  exclusive_access = 0x01,
  reboot = 0x02,
  flash_erase = 0x03,
  read = 0x84,  // the top bit: an IN data phase
  write = 0x05,
  exit_xip = 0x06,
};
std::string_view command_name(CommandId id);
constexpr bool has_in_data(CommandId id) { return (static_cast<std::uint8_t>(id) & 0x80u) != 0; }

struct Command {
  CommandId id{};
  std::uint8_t args_bytes = 0;
  std::uint32_t transfer_length = 0;
  std::array<std::uint8_t, kArgsBytesMax> args{};
};

// EXCLUSIVE_ACCESS's argument: 1 locks the mass-storage drive out while we write; 0 releases it.
Command exclusive_access(bool exclusive);
Command exit_xip();
Command flash_erase(std::uint32_t address, std::uint32_t bytes);
Command write(std::uint32_t address, std::uint32_t bytes);
Command read(std::uint32_t address, std::uint32_t bytes);
// Reboot after delay_ms; pc 0 boots from flash as after power-up.
Command reboot(std::uint32_t pc, std::uint32_t sp, std::uint32_t delay_ms);

std::array<std::uint8_t, kCommandBytes> encode(const Command& command, std::uint32_t token);

// The status codes of GET_COMMAND_STATUS.
enum class Status : std::uint32_t {
  ok = 0,
  unknown_cmd = 1,
  invalid_cmd_length = 2,
  invalid_transfer_length = 3,
  invalid_address = 4,
  bad_alignment = 5,
  interleaved_write = 6,
  rebooting = 7,
  unknown_error = 8,
};
std::string_view status_name(std::uint32_t code);  // "INVALID_ADDRESS"; "status 42" is not returned: "unknown status"

struct CommandStatus {
  std::uint32_t token = 0;
  std::uint32_t status = 0;
  std::uint8_t command_id = 0;
  bool in_progress = false;
};
// nullopt unless exactly kStatusBytes bytes.
std::optional<CommandStatus> decode_status(std::span<const std::uint8_t> bytes);

}  // namespace radbake::flash::picoboot
