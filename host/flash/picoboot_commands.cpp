#include "flash/picoboot_commands.h"

namespace radbake::flash::picoboot {
namespace {

void put32(std::uint8_t* at, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) at[k] = static_cast<std::uint8_t>(v >> (8 * k));
}
std::uint32_t get32(const std::uint8_t* at) {
  return static_cast<std::uint32_t>(at[0]) | static_cast<std::uint32_t>(at[1]) << 8 | static_cast<std::uint32_t>(at[2]) << 16 |
         static_cast<std::uint32_t>(at[3]) << 24;
}

// FLASH_ERASE, WRITE and READ take a range: dAddr, dSize.
Command range(CommandId id, std::uint32_t address, std::uint32_t bytes, std::uint32_t transfer) {
  Command c{id, 8, transfer, {}};
  put32(&c.args[0], address);
  put32(&c.args[4], bytes);
  return c;
}

}  // namespace

std::string_view command_name(CommandId id) {
  switch (id) {
    case CommandId::exclusive_access: return "EXCLUSIVE_ACCESS";
    case CommandId::reboot: return "REBOOT";
    case CommandId::flash_erase: return "FLASH_ERASE";
    case CommandId::read: return "READ";
    case CommandId::write: return "WRITE";
    case CommandId::exit_xip: return "EXIT_XIP";
  }
  return "unknown command";
}

Command exclusive_access(bool exclusive) {
  Command c{CommandId::exclusive_access, 1, 0, {}};
  c.args[0] = exclusive ? 1 : 0;
  return c;
}
Command exit_xip() { return {CommandId::exit_xip, 0, 0, {}}; }
Command flash_erase(std::uint32_t address, std::uint32_t bytes) { return range(CommandId::flash_erase, address, bytes, 0); }
Command write(std::uint32_t address, std::uint32_t bytes) { return range(CommandId::write, address, bytes, bytes); }
Command read(std::uint32_t address, std::uint32_t bytes) { return range(CommandId::read, address, bytes, bytes); }
Command reboot(std::uint32_t pc, std::uint32_t sp, std::uint32_t delay_ms) {
  Command c{CommandId::reboot, 12, 0, {}};
  put32(&c.args[0], pc);
  put32(&c.args[4], sp);
  put32(&c.args[8], delay_ms);
  return c;
}

std::array<std::uint8_t, kCommandBytes> encode(const Command& command, std::uint32_t token) {
  std::array<std::uint8_t, kCommandBytes> out{};
  put32(&out[0], kMagic);
  put32(&out[4], token);
  out[8] = static_cast<std::uint8_t>(command.id);
  out[9] = command.args_bytes;
  // out[10..11]: reserved, zero.
  put32(&out[12], command.transfer_length);
  for (std::size_t k = 0; k < kArgsBytesMax; ++k) out[16 + k] = command.args[k];
  return out;
}

std::string_view status_name(std::uint32_t code) {
  static constexpr std::string_view kNames[] = {"OK",
                                                "UNKNOWN_CMD",
                                                "INVALID_CMD_LENGTH",
                                                "INVALID_TRANSFER_LENGTH",
                                                "INVALID_ADDRESS",
                                                "BAD_ALIGNMENT",
                                                "INTERLEAVED_WRITE",
                                                "REBOOTING",
                                                "UNKNOWN_ERROR"};
  return code < std::size(kNames) ? kNames[code] : "unknown status";
}

std::optional<CommandStatus> decode_status(std::span<const std::uint8_t> bytes) {
  if (bytes.size() != kStatusBytes) return std::nullopt;
  return CommandStatus{get32(&bytes[0]), get32(&bytes[4]), bytes[8], bytes[9] != 0};
}

}  // namespace radbake::flash::picoboot
