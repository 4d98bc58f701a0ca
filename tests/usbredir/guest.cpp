#include "usbredir/guest.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace radbake::usbredir_test {
namespace {

Guest& self(void* priv) { return *static_cast<Guest*>(priv); }

std::vector<std::uint8_t> take(usbredirparser* parser, std::uint8_t* data, int length) {
  std::vector<std::uint8_t> bytes(data, data + (data != nullptr ? length : 0));
  if (data != nullptr) usbredirparser_free_packet_data(parser, data);
  return bytes;
}

}  // namespace

Guest::Guest(int fd) : parser_(usbredirparser_create()), fd_(fd) {
  ::fcntl(fd_, F_SETFL, ::fcntl(fd_, F_GETFL) | O_NONBLOCK);
  usbredirparser* p = parser_;
  p->priv = this;
  p->read_func = [](void* priv, std::uint8_t* data, int count) -> int {
    const ssize_t n = ::read(self(priv).fd_, data, static_cast<std::size_t>(count));
    if (n > 0) return static_cast<int>(n);
    return n < 0 && errno == EAGAIN ? 0 : -1;
  };
  p->write_func = [](void* priv, std::uint8_t* data, int count) -> int {
    const ssize_t n = ::write(self(priv).fd_, data, static_cast<std::size_t>(count));
    if (n >= 0) return static_cast<int>(n);
    return errno == EAGAIN ? 0 : -1;
  };
  p->log_func = [](void*, int level, const char* message) {
    if (level <= usbredirparser_warning) std::fprintf(stderr, "guest parser: %s\n", message);
  };
  p->hello_func = [](void* priv, usb_redir_hello_header*) { self(priv).hello = true; };
  p->device_connect_func = [](void* priv, usb_redir_device_connect_header* h) { self(priv).connect = *h; };
  p->interface_info_func = [](void* priv, usb_redir_interface_info_header* h) { self(priv).interfaces = *h; };
  p->ep_info_func = [](void* priv, usb_redir_ep_info_header* h) { self(priv).endpoints = *h; };
  p->configuration_status_func = [](void* priv, std::uint64_t id, usb_redir_configuration_status_header* h) {
    self(priv).configurations[id] = *h;
  };
  p->interrupt_receiving_status_func = [](void* priv, std::uint64_t id, usb_redir_interrupt_receiving_status_header* h) {
    self(priv).receiving[id] = *h;
  };
  p->control_packet_func = [](void* priv, std::uint64_t id, usb_redir_control_packet_header* h, std::uint8_t* data, int length) {
    Guest& g = self(priv);
    g.controls[id] = {h->status, take(g.parser_, data, length)};
  };
  p->bulk_packet_func = [](void* priv, std::uint64_t id, usb_redir_bulk_packet_header* h, std::uint8_t* data, int length) {
    Guest& g = self(priv);
    g.answers[id] = {h->endpoint, h->status, h->length | std::uint32_t{h->length_high} << 16, take(g.parser_, data, length)};
  };
  p->interrupt_packet_func = [](void* priv, std::uint64_t id, usb_redir_interrupt_packet_header* h, std::uint8_t* data,
                                int length) {
    Guest& g = self(priv);
    DataAnswer a{h->endpoint, h->status, h->length, take(g.parser_, data, length)};
    if ((h->endpoint & 0x80) != 0) g.interrupt_in.push_back(std::move(a));
    else g.answers[id] = std::move(a);
  };
  // QEMU's capabilities, less bulk receiving and filters (which the device does not offer).
  std::uint32_t caps[USB_REDIR_CAPS_SIZE] = {};
  for (int cap : {usb_redir_cap_connect_device_version, usb_redir_cap_ep_info_max_packet_size, usb_redir_cap_64bits_ids,
                  usb_redir_cap_32bits_bulk_length})
    usbredirparser_caps_set_cap(caps, cap);
  char version[] = "radbake usbredir test guest";
  usbredirparser_init(p, version, caps, USB_REDIR_CAPS_SIZE, 0);
}

Guest::~Guest() { usbredirparser_destroy(parser_); }

void Guest::exchange() {
  while (usbredirparser_has_data_to_write(parser_) > 0)
    if (usbredirparser_do_write(parser_) != 0) break;
  usbredirparser_do_read(parser_);
}

std::uint64_t Guest::control(std::uint8_t request_type, std::uint8_t request, std::uint16_t value, std::uint16_t index,
                             std::uint16_t length, std::span<const std::uint8_t> out) {
  usb_redir_control_packet_header h{};
  h.endpoint = request_type & 0x80;
  h.requesttype = request_type;
  h.request = request;
  h.value = value;
  h.index = index;
  h.length = length;
  std::vector<std::uint8_t> bytes(out.begin(), out.end());
  usbredirparser_send_control_packet(parser_, next_id_, &h, bytes.empty() ? nullptr : bytes.data(),
                                     static_cast<int>(bytes.size()));
  return next_id_++;
}

std::uint64_t Guest::bulk_out(std::uint8_t endpoint, std::span<const std::uint8_t> bytes) {
  usb_redir_bulk_packet_header h{};
  h.endpoint = endpoint;
  h.length = static_cast<std::uint16_t>(bytes.size());
  h.length_high = static_cast<std::uint16_t>(bytes.size() >> 16);
  std::vector<std::uint8_t> copy(bytes.begin(), bytes.end());
  usbredirparser_send_bulk_packet(parser_, next_id_, &h, copy.data(), static_cast<int>(copy.size()));
  return next_id_++;
}

std::uint64_t Guest::bulk_in(std::uint8_t endpoint, std::uint32_t length) {
  usb_redir_bulk_packet_header h{};
  h.endpoint = endpoint;
  h.length = static_cast<std::uint16_t>(length);
  h.length_high = static_cast<std::uint16_t>(length >> 16);
  usbredirparser_send_bulk_packet(parser_, next_id_, &h, nullptr, 0);
  return next_id_++;
}

std::uint64_t Guest::interrupt_out(std::uint8_t endpoint, std::span<const std::uint8_t> bytes) {
  usb_redir_interrupt_packet_header h{};
  h.endpoint = endpoint;
  h.length = static_cast<std::uint16_t>(bytes.size());
  std::vector<std::uint8_t> copy(bytes.begin(), bytes.end());
  usbredirparser_send_interrupt_packet(parser_, next_id_, &h, copy.data(), static_cast<int>(copy.size()));
  return next_id_++;
}

std::uint64_t Guest::set_configuration(std::uint8_t value) {
  usb_redir_set_configuration_header h{value};
  usbredirparser_send_set_configuration(parser_, next_id_, &h);
  return next_id_++;
}

std::uint64_t Guest::start_interrupt_receiving(std::uint8_t endpoint) {
  usb_redir_start_interrupt_receiving_header h{endpoint};
  usbredirparser_send_start_interrupt_receiving(parser_, next_id_, &h);
  return next_id_++;
}

void Guest::cancel(std::uint64_t id) { usbredirparser_send_cancel_data_packet(parser_, id); }

void Guest::reset() { usbredirparser_send_reset(parser_); }

}  // namespace radbake::usbredir_test
