// The usb-redir peer QEMU's usb-redir device is, in the test's process: a usbredirparser on the
// "usb guest" side of a socketpair whose other end the emulator's controller driver serves. It
// records what the device side sends and sends what a guest kernel's requests turn into.
#pragma once

#include <usbredirparser.h>

#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <vector>

namespace radbake::usbredir_test {

struct DataAnswer {
  std::uint8_t endpoint = 0;
  std::uint8_t status = 0;
  std::uint32_t length = 0;
  std::vector<std::uint8_t> data;
};

struct ControlAnswer {
  std::uint8_t status = 0;
  std::vector<std::uint8_t> data;
};

class Guest {
 public:
  explicit Guest(int fd);
  ~Guest();
  Guest(const Guest&) = delete;
  Guest& operator=(const Guest&) = delete;

  // Sends what is queued and reads what arrived (non-blocking).
  void exchange();

  // Requests, each returning the id its answer will carry.
  std::uint64_t control(std::uint8_t request_type, std::uint8_t request, std::uint16_t value, std::uint16_t index,
                        std::uint16_t length, std::span<const std::uint8_t> out = {});
  std::uint64_t bulk_out(std::uint8_t endpoint, std::span<const std::uint8_t> bytes);
  std::uint64_t bulk_in(std::uint8_t endpoint, std::uint32_t length);
  std::uint64_t interrupt_out(std::uint8_t endpoint, std::span<const std::uint8_t> bytes);
  std::uint64_t set_configuration(std::uint8_t value);
  std::uint64_t start_interrupt_receiving(std::uint8_t endpoint);
  void cancel(std::uint64_t id);
  void reset();

  // What the device side sent.
  bool hello = false;
  std::optional<usb_redir_device_connect_header> connect;
  std::optional<usb_redir_interface_info_header> interfaces;
  std::optional<usb_redir_ep_info_header> endpoints;
  std::map<std::uint64_t, ControlAnswer> controls;
  std::map<std::uint64_t, DataAnswer> answers;  // bulk and interrupt OUT answers, by id
  std::map<std::uint64_t, usb_redir_configuration_status_header> configurations;
  std::map<std::uint64_t, usb_redir_interrupt_receiving_status_header> receiving;
  std::vector<DataAnswer> interrupt_in;  // unsolicited interrupt IN packets, in order
  usbredirparser* parser() { return parser_; }

 private:
  usbredirparser* parser_;
  int fd_;
  std::uint64_t next_id_ = 1;
};

}  // namespace radbake::usbredir_test
