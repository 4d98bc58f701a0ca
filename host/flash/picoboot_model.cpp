#include "flash/picoboot_model.h"

#include <algorithm>

namespace radbake::flash {
namespace {

using picoboot::CommandId;
using picoboot::Status;

std::uint32_t get32(std::span<const std::uint8_t> b, std::size_t at) {
  return static_cast<std::uint32_t>(b[at]) | static_cast<std::uint32_t>(b[at + 1]) << 8 |
         static_cast<std::uint32_t>(b[at + 2]) << 16 | static_cast<std::uint32_t>(b[at + 3]) << 24;
}

// The argument size each command takes (the ROM refuses any other with INVALID_CMD_LENGTH).
std::optional<std::uint8_t> args_bytes_of(std::uint8_t id) {
  switch (static_cast<CommandId>(id)) {
    case CommandId::exclusive_access: return 1;
    case CommandId::reboot: return 12;
    case CommandId::flash_erase:
    case CommandId::read:
    case CommandId::write: return 8;
    case CommandId::exit_xip: return 0;
  }
  return std::nullopt;
}

}  // namespace

LinkResult PicobootModel::refuse(Status status) {
  status_ = static_cast<std::uint32_t>(status);
  phase_ = Phase::stalled;
  return LinkResult::stalled;
}

// The ROM takes the command packet, then stalls the data or acknowledgement that would follow.
LinkResult PicobootModel::refuse_after_command(Status status) {
  refuse(status);
  return LinkResult::ok;
}

LinkResult PicobootModel::bulk_out(std::span<const std::uint8_t> bytes) {
  if (gone()) return LinkResult::gone;
  switch (phase_) {
    case Phase::stalled: return LinkResult::stalled;
    case Phase::command: {
      // The command itself is received; a refusal stalls what follows.
      if (bytes.size() != picoboot::kCommandBytes || get32(bytes, 0) != picoboot::kMagic) return refuse(Status::unknown_cmd);
      token_ = get32(bytes, 4);
      command_id_ = bytes[8];
      const std::uint32_t transfer = get32(bytes, 12);
      const auto expected = args_bytes_of(command_id_);
      if (!expected) return refuse_after_command(Status::unknown_cmd);
      if (bytes[9] != *expected) return refuse_after_command(Status::invalid_cmd_length);
      const auto id = static_cast<CommandId>(command_id_);
      address_ = get32(bytes, 16);
      length_ = get32(bytes, 20);
      const bool ranged = id == CommandId::flash_erase || id == CommandId::write || id == CommandId::read;
      if (transfer != ((id == CommandId::write || id == CommandId::read) ? length_ : 0u))
        return refuse_after_command(Status::invalid_transfer_length);
      if (ranged) {
        const std::uint32_t align = id == CommandId::flash_erase ? picoboot::kSectorBytes
                                    : id == CommandId::write     ? picoboot::kPageBytes
                                                                 : 1;
        if (address_ < picoboot::kFlashBase || address_ - picoboot::kFlashBase + std::uint64_t{length_} > kFlashBytes)
          return refuse_after_command(Status::invalid_address);
        if (address_ % align != 0 || length_ % align != 0) return refuse_after_command(Status::bad_alignment);
        if (refuse_from && id != CommandId::read && address_ + length_ > *refuse_from)
          return refuse_after_command(Status::invalid_address);
      }
      status_ = static_cast<std::uint32_t>(Status::ok);
      commands.push_back(id);
      tokens.push_back(token_);
      data_.clear();
      switch (id) {
        case CommandId::exclusive_access: exclusive = bytes[16] != 0; break;
        case CommandId::exit_xip: xip_exited = true; break;
        case CommandId::flash_erase:
          std::fill_n(flash.begin() + (address_ - picoboot::kFlashBase), length_, std::uint8_t{0xFF});
          break;
        case CommandId::reboot:
          rebooted = true;
          reboot_delay_ms = get32(bytes, 24);
          break;
        case CommandId::read:
        case CommandId::write: break;
      }
      phase_ = id == CommandId::write ? Phase::data_out : id == CommandId::read ? Phase::data_in : Phase::ack_in;
      return LinkResult::ok;
    }
    case Phase::data_out:
      data_.insert(data_.end(), bytes.begin(), bytes.end());
      if (data_.size() > length_) return refuse(Status::invalid_transfer_length);
      if (data_.size() == length_) execute_out();
      return LinkResult::ok;
    case Phase::ack_out:
      if (!bytes.empty()) return refuse(Status::unknown_error);
      phase_ = Phase::command;
      return LinkResult::ok;
    case Phase::data_in:
    case Phase::ack_in: return refuse(Status::unknown_error);  // the host went the wrong way
  }
  return LinkResult::failed;
}

void PicobootModel::execute_out() {
  const std::uint32_t base = address_ - picoboot::kFlashBase;
  for (std::uint32_t k = 0; k < length_; ++k) {
    std::uint8_t value = data_[k];
    if (corrupt_address && address_ + k == *corrupt_address) value &= 0xFE;
    flash[base + k] &= value;  // NOR: programming clears bits only
  }
  phase_ = Phase::ack_in;
}

LinkResult PicobootModel::bulk_in(std::span<std::uint8_t> into, std::size_t& received) {
  received = 0;
  if (gone()) return LinkResult::gone;
  switch (phase_) {
    case Phase::stalled: return LinkResult::stalled;
    case Phase::data_in: {
      // Packets of 64 bytes, as the ROM's endpoint sends them, up to what the host asked.
      const std::size_t left = length_ - data_.size();
      const std::size_t n = std::min({into.size(), left, std::size_t{64}});
      const std::uint32_t from = address_ - picoboot::kFlashBase + static_cast<std::uint32_t>(data_.size());
      std::copy_n(flash.begin() + from, n, into.begin());
      data_.insert(data_.end(), flash.begin() + from, flash.begin() + from + static_cast<std::ptrdiff_t>(n));
      received = n;
      if (data_.size() == length_) phase_ = Phase::ack_out;
      return LinkResult::ok;
    }
    case Phase::ack_in:
      if (static_cast<CommandId>(command_id_) == CommandId::write) ++writes_done_;  // a write is done once acknowledged
      phase_ = Phase::command;
      return LinkResult::ok;
    case Phase::command: return LinkResult::timeout;  // nothing to send: the host would wait
    case Phase::data_out:
    case Phase::ack_out: return refuse(Status::unknown_error);
  }
  return LinkResult::failed;
}

std::optional<std::array<std::uint8_t, picoboot::kStatusBytes>> PicobootModel::command_status() {
  ++status_requests;
  if (gone()) return std::nullopt;
  std::array<std::uint8_t, picoboot::kStatusBytes> out{};
  for (int k = 0; k < 4; ++k) {
    out[k] = static_cast<std::uint8_t>(token_ >> (8 * k));
    out[4 + k] = static_cast<std::uint8_t>(status_ >> (8 * k));
  }
  out[8] = command_id_;
  return out;
}

LinkResult PicobootModel::interface_reset() {
  ++interface_resets;
  if (gone()) return LinkResult::gone;
  phase_ = Phase::command;
  return LinkResult::ok;
}

}  // namespace radbake::flash
