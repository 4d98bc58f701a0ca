#include "flash/picoboot_client.h"

#include <string>

#include "flash/flash_error.h"

namespace radbake::flash {
void PicobootClient::fail(const picoboot::Command& command, std::uint32_t address, LinkResult result, const char* stage) {
  std::string what = std::string(picoboot::command_name(command.id));
  if (command.transfer_length > 0 || command.id == picoboot::CommandId::flash_erase) what += " at " + hex(address);
  switch (result) {
    case LinkResult::gone: throw FlashError(FlashError::Kind::device_gone, what + ": the device left the bus (" + stage + ")");
    case LinkResult::timeout: throw FlashError(FlashError::Kind::timeout, what + ": no answer from the boot ROM (" + stage + ")");
    case LinkResult::stalled: break;
    case LinkResult::failed: throw FlashError(FlashError::Kind::io, what + ": the transfer failed (" + stage + ")");
    case LinkResult::ok: throw FlashError(FlashError::Kind::io, what + ": " + stage);
  }
  // Refused: the status says why; the interface is reset so a caller may go on (or report).
  const auto bytes = link_.command_status();
  const auto status = bytes ? picoboot::decode_status(*bytes) : std::nullopt;
  link_.interface_reset();
  if (!status)
    throw FlashError(FlashError::Kind::command_failed, what + ": refused (" + stage + "), and GET_COMMAND_STATUS failed");
  throw FlashError(FlashError::Kind::command_failed, what + ": refused by the boot ROM: " +
                                                         std::string(picoboot::status_name(status->status)) + " (" + stage + ")");
}

void PicobootClient::run(const picoboot::Command& command, std::uint32_t address, std::span<const std::uint8_t> out,
                         std::span<std::uint8_t> in) {
  const auto bytes = picoboot::encode(command, token_++);
  if (const LinkResult r = link_.bulk_out(bytes); r != LinkResult::ok) fail(command, address, r, "command");
  const bool in_data = picoboot::has_in_data(command.id);
  if (command.transfer_length > 0) {
    if (in_data) {
      std::size_t got = 0;
      while (got < in.size()) {  // bounded: each read takes at least one byte or fails
        std::size_t n = 0;
        if (const LinkResult r = link_.bulk_in(in.subspan(got), n); r != LinkResult::ok) fail(command, address, r, "data");
        if (n == 0) fail(command, address, LinkResult::ok, "the data phase ended early");
        got += n;
      }
    } else if (const LinkResult r = link_.bulk_out(out); r != LinkResult::ok) {
      fail(command, address, r, "data");
    }
  }
  // The acknowledgement: a zero-length transfer opposite to the data phase (IN when none).
  if (in_data) {
    if (const LinkResult r = link_.bulk_out({}); r != LinkResult::ok) fail(command, address, r, "acknowledgement");
  } else {
    std::uint8_t spare[1];
    std::size_t n = 0;
    if (const LinkResult r = link_.bulk_in(spare, n); r != LinkResult::ok) fail(command, address, r, "acknowledgement");
    if (n != 0) fail(command, address, LinkResult::ok, "the acknowledgement carried data");
  }
}

void PicobootClient::exclusive_access(bool exclusive) { run(picoboot::exclusive_access(exclusive), 0, {}, {}); }
void PicobootClient::exit_xip() { run(picoboot::exit_xip(), 0, {}, {}); }
void PicobootClient::flash_erase(std::uint32_t address, std::uint32_t bytes) {
  run(picoboot::flash_erase(address, bytes), address, {}, {});
}
void PicobootClient::write(std::uint32_t address, std::span<const std::uint8_t> bytes) {
  run(picoboot::write(address, static_cast<std::uint32_t>(bytes.size())), address, bytes, {});
}
std::vector<std::uint8_t> PicobootClient::read(std::uint32_t address, std::uint32_t bytes) {
  std::vector<std::uint8_t> out(bytes);
  run(picoboot::read(address, bytes), address, {}, out);
  return out;
}
void PicobootClient::reboot(std::uint32_t delay_ms) { run(picoboot::reboot(0, picoboot::kSramEnd, delay_ms), 0, {}, {}); }

}  // namespace radbake::flash
