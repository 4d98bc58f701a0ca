#include "bootrom_usbredir.h"

#include <fcntl.h>
#include <poll.h>
#include <unistd.h>
#include <usbredirparser.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <deque>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace radbake::emulator {
namespace {

using flash::LinkResult;
using flash::PicobootModel;

// The PICOBOOT interface's endpoints, as the RP2040's ROM numbers them, and EP0's packet size.
constexpr std::uint8_t kEpOut = 0x03, kEpIn = 0x84;
constexpr std::uint16_t kMaxPacket = 64;
constexpr std::uint16_t kBootromVendor = 0x2E8A, kBootromProduct = 0x0003, kBootromRelease = 0x0100;
// bmRequestType of the interface's two vendor requests, and standard requests we answer.
constexpr std::uint8_t kVendorInterfaceIn = 0xC1, kVendorInterfaceOut = 0x41;
constexpr std::uint8_t kGetStatus = 0x00, kClearFeature = 0x01, kGetDescriptor = 0x06;

std::vector<std::uint8_t> device_descriptor() {
  return {18,
          1,
          0x10,
          0x01,
          0,
          0,
          0,
          kMaxPacket,
          kBootromVendor & 0xFF,
          kBootromVendor >> 8,
          kBootromProduct & 0xFF,
          kBootromProduct >> 8,
          kBootromRelease & 0xFF,
          kBootromRelease >> 8,
          1,
          2,
          3,
          1};
}

// One configuration, one interface (vendor class 0xFF, subclass 0, protocol 0), two bulk endpoints.
std::vector<std::uint8_t> configuration_descriptor() {
  return {9, 2, 32,     0,    1,          1,    0,    0x80, 50,  // 100 mA, bus powered
          9, 4, 0,      0,    2,          0xFF, 0x00, 0x00, 0,   // the PICOBOOT interface
          7, 5, kEpOut, 0x02, kMaxPacket, 0,    0,    7,    5,  kEpIn, 0x02, kMaxPacket, 0, 0};
}

std::vector<std::uint8_t> string_descriptor(const std::string& text) {
  std::vector<std::uint8_t> out{static_cast<std::uint8_t>(2 + 2 * text.size()), 3};
  for (char c : text) out.insert(out.end(), {static_cast<std::uint8_t>(c), 0});  // ASCII as UTF-16LE
  return out;
}

struct PendingIn {
  std::uint64_t id;
  std::uint32_t length;
};

struct Rom {
  Rom(PicobootModel& m, std::string s) : model(m), serial(std::move(s)) {}
  PicobootModel& model;
  std::string serial;
  usbredirparser* parser = nullptr;
  int fd = -1;
  bool broken = false, hello = false, announced = false;
  bool vanished = false, reboot_acknowledged = false;
  std::deque<PendingIn> pending_in;
};

Rom& rom_of(void* priv) { return *static_cast<Rom*>(priv); }

void announce(Rom& rom) {
  usb_redir_interface_info_header interfaces{};
  interfaces.interface_count = 1;
  interfaces.interface_class[0] = 0xFF;
  usb_redir_ep_info_header endpoints{};
  std::fill(std::begin(endpoints.type), std::end(endpoints.type), std::uint8_t{usb_redir_type_invalid});
  // usb-redir's endpoint slots: OUT 0-15, IN 16-31.
  for (int s : {0, 16}) endpoints.type[s] = usb_redir_type_control, endpoints.max_packet_size[s] = kMaxPacket;
  for (int s : {kEpOut & 0x0F, 16 + (kEpIn & 0x0F)})
    endpoints.type[s] = usb_redir_type_bulk, endpoints.max_packet_size[s] = kMaxPacket;
  usb_redir_device_connect_header connect{};
  connect.speed = usb_redir_speed_full;
  connect.vendor_id = kBootromVendor;
  connect.product_id = kBootromProduct;
  connect.device_version_bcd = kBootromRelease;
  usbredirparser_send_interface_info(rom.parser, &interfaces);
  usbredirparser_send_ep_info(rom.parser, &endpoints);
  usbredirparser_send_device_connect(rom.parser, &connect);
  rom.announced = true;
}

// The answer to a control request: its IN data, or nullopt to stall it.
std::optional<std::vector<std::uint8_t>> control(Rom& rom, const usb_redir_control_packet_header& h) {
  if (h.requesttype == 0x80 && h.request == kGetDescriptor) {
    switch (h.value >> 8) {
      case 1: return device_descriptor();
      case 2: return configuration_descriptor();
      case 3:
        switch (h.value & 0xFF) {
          case 0: return std::vector<std::uint8_t>{4, 3, 0x09, 0x04};  // US English
          case 1: return string_descriptor("Raspberry Pi");
          case 2: return string_descriptor("RP2 Boot");
          case 3: return string_descriptor(rom.serial);
        }
    }
    return std::nullopt;
  }
  if ((h.requesttype & 0xE0) == 0x80 && h.request == kGetStatus) return std::vector<std::uint8_t>{0, 0};
  // The client clears both endpoints' halts after INTERFACE_RESET; the model's own state says
  // whether they stall, so there is nothing else to clear.
  if (h.requesttype == 0x02 && h.request == kClearFeature && h.value == 0) return std::vector<std::uint8_t>{};
  if (h.requesttype == kVendorInterfaceIn && h.request == flash::picoboot::kIfCmdStatus && h.index == 0) {
    const auto status = rom.model.command_status();
    if (!status) return std::nullopt;
    return std::vector<std::uint8_t>(status->begin(), status->end());
  }
  if (h.requesttype == kVendorInterfaceOut && h.request == flash::picoboot::kIfReset && h.index == 0) {
    if (rom.model.interface_reset() != LinkResult::ok) return std::nullopt;
    return std::vector<std::uint8_t>{};
  }
  return std::nullopt;
}

void on_control(void* priv, std::uint64_t id, usb_redir_control_packet_header* h, std::uint8_t* data, int) {
  Rom& rom = rom_of(priv);
  if (data != nullptr) usbredirparser_free_packet_data(rom.parser, data);
  auto answer = control(rom, *h);
  usb_redir_control_packet_header reply = *h;
  const bool in = (h->requesttype & 0x80) != 0;
  if (answer && in && answer->size() > h->length) answer->resize(h->length);
  reply.status = answer ? usb_redir_success : usb_redir_stall;
  reply.length = answer ? (in ? static_cast<std::uint16_t>(answer->size()) : h->length) : 0;
  const bool with_data = answer && in && !answer->empty();
  usbredirparser_send_control_packet(rom.parser, id, &reply, with_data ? answer->data() : nullptr,
                                     with_data ? static_cast<int>(answer->size()) : 0);
}

std::uint8_t status_of(LinkResult r) {
  switch (r) {
    case LinkResult::ok: return usb_redir_success;
    case LinkResult::stalled: return usb_redir_stall;
    case LinkResult::timeout:
    case LinkResult::gone:
    case LinkResult::failed: break;
  }
  return usb_redir_ioerror;
}

void send_bulk(Rom& rom, std::uint64_t id, std::uint8_t endpoint, std::uint8_t status, std::vector<std::uint8_t>* in,
               std::uint32_t out_length) {
  usb_redir_bulk_packet_header h{};
  h.endpoint = endpoint;
  h.status = status;
  const std::uint32_t length = in ? static_cast<std::uint32_t>(in->size()) : out_length;
  h.length = static_cast<std::uint16_t>(length);
  h.length_high = static_cast<std::uint16_t>(length >> 16);
  const bool with_data = in && !in->empty();
  usbredirparser_send_bulk_packet(rom.parser, id, &h, with_data ? in->data() : nullptr,
                                  with_data ? static_cast<int>(in->size()) : 0);
}

// The oldest IN request, if the model has something to send: a READ's data as one transfer of
// 64-byte packets up to what the host asked, or an acknowledgement. Nothing yet: it waits.
bool serve_in(Rom& rom) {
  if (rom.pending_in.empty() || rom.vanished) return false;
  const PendingIn request = rom.pending_in.front();
  std::vector<std::uint8_t> in(request.length);
  std::size_t got = 0, n = 0;
  LinkResult r;
  do {
    r = rom.model.bulk_in(std::span(in).subspan(got), n);
    got += n;
  } while (r == LinkResult::ok && n == kMaxPacket && got < in.size() && rom.model.in_data_left() > 0);
  if (r == LinkResult::timeout) return false;  // no command wants this IN yet: the host waits (a NAK)
  if (r == LinkResult::gone) return rom.vanished = true, false;
  rom.pending_in.pop_front();
  in.resize(r == LinkResult::ok ? got : 0);
  send_bulk(rom, request.id, kEpIn, status_of(r), &in, 0);
  // REBOOT's acknowledgement went out: the ROM reboots after the command's delay.
  if (r == LinkResult::ok && got == 0 && rom.model.rebooted) rom.reboot_acknowledged = true;
  return true;
}

void on_bulk(void* priv, std::uint64_t id, usb_redir_bulk_packet_header* h, std::uint8_t* data, int data_length) {
  Rom& rom = rom_of(priv);
  const std::uint32_t length = h->length | std::uint32_t{h->length_high} << 16;
  // An IN request for more than the whole flash is no READ's: refused rather than allocated.
  if (h->endpoint == kEpIn && data_length == 0 && length <= PicobootModel::kFlashBytes) {
    rom.pending_in.push_back({id, length});
  } else if (h->endpoint == kEpOut && static_cast<std::uint32_t>(data_length) == length) {
    const LinkResult r = rom.model.bulk_out(std::span<const std::uint8_t>(data, length));
    if (r == LinkResult::gone) rom.vanished = true;
    else send_bulk(rom, id, kEpOut, status_of(r), nullptr, r == LinkResult::ok ? length : 0);
  } else {
    send_bulk(rom, id, h->endpoint, usb_redir_inval, nullptr, 0);  // no such endpoint, or a malformed request
  }
  if (data != nullptr) usbredirparser_free_packet_data(rom.parser, data);
  while (serve_in(rom)) {
  }
}

void on_cancel(void* priv, std::uint64_t id) {
  Rom& rom = rom_of(priv);
  for (auto r = rom.pending_in.begin(); r != rom.pending_in.end(); ++r)
    if (r->id == id) {
      std::vector<std::uint8_t> none;
      send_bulk(rom, id, kEpIn, usb_redir_cancelled, &none, 0);
      rom.pending_in.erase(r);
      return;
    }
}

void on_reset(void* priv) {
  Rom& rom = rom_of(priv);
  for (const PendingIn& r : rom.pending_in) {
    std::vector<std::uint8_t> none;
    send_bulk(rom, r.id, kEpIn, usb_redir_cancelled, &none, 0);
  }
  rom.pending_in.clear();
}

void send_configuration(Rom& rom, std::uint64_t id) {
  usb_redir_configuration_status_header s{};
  s.status = usb_redir_success;
  s.configuration = 1;
  usbredirparser_send_configuration_status(rom.parser, id, &s);
}

void on_set_configuration(void* priv, std::uint64_t id, usb_redir_set_configuration_header*) {
  send_configuration(rom_of(priv), id);
}
void on_get_configuration(void* priv, std::uint64_t id) { send_configuration(rom_of(priv), id); }

void on_set_alt_setting(void* priv, std::uint64_t id, usb_redir_set_alt_setting_header* h) {
  usb_redir_alt_setting_status_header s{};
  s.status = h->interface == 0 && h->alt == 0 ? usb_redir_success : usb_redir_inval;
  s.interface = h->interface;
  usbredirparser_send_alt_setting_status(rom_of(priv).parser, id, &s);
}

void on_get_alt_setting(void* priv, std::uint64_t id, usb_redir_get_alt_setting_header* h) {
  usb_redir_alt_setting_status_header s{};
  s.status = h->interface == 0 ? usb_redir_success : usb_redir_inval;
  s.interface = h->interface;
  usbredirparser_send_alt_setting_status(rom_of(priv).parser, id, &s);
}

int read_peer(void* priv, std::uint8_t* data, int count) {
  Rom& rom = rom_of(priv);
  const ssize_t n = ::read(rom.fd, data, static_cast<std::size_t>(count));
  if (n > 0) return static_cast<int>(n);
  if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)) return 0;
  rom.broken = true;
  return -1;
}

int write_peer(void* priv, std::uint8_t* data, int count) {
  Rom& rom = rom_of(priv);
  const ssize_t n = ::write(rom.fd, data, static_cast<std::size_t>(count));
  if (n >= 0) return static_cast<int>(n);
  if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) return 0;
  rom.broken = true;
  return -1;
}

void log_peer(void*, int level, const char* message) {
  if (level <= usbredirparser_warning) std::fprintf(stderr, "radbake-emulator: boot ROM: usbredir: %s\n", message);
}

// What is queued goes out before the device leaves the bus (a second at most).
void flush(Rom& rom) {
  for (int k = 0; k < 100 && !rom.broken && usbredirparser_has_data_to_write(rom.parser) > 0; ++k) {
    pollfd p{rom.fd, POLLOUT, 0};
    ::poll(&p, 1, 10);
    usbredirparser_do_write(rom.parser);
  }
}

}  // namespace

BootromExit serve_bootrom(int fd, flash::PicobootModel& model, const std::string& serial) {
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
  Rom rom(model, serial);
  rom.fd = fd;
  usbredirparser* p = usbredirparser_create();
  p->priv = &rom;
  p->log_func = log_peer;
  p->read_func = read_peer;
  p->write_func = write_peer;
  p->hello_func = [](void* priv, usb_redir_hello_header*) { rom_of(priv).hello = true; };
  p->reset_func = on_reset;
  p->set_configuration_func = on_set_configuration;
  p->get_configuration_func = on_get_configuration;
  p->set_alt_setting_func = on_set_alt_setting;
  p->get_alt_setting_func = on_get_alt_setting;
  p->cancel_data_packet_func = on_cancel;
  p->control_packet_func = on_control;
  p->bulk_packet_func = on_bulk;
  std::uint32_t caps[USB_REDIR_CAPS_SIZE] = {};
  for (int cap : {usb_redir_cap_connect_device_version, usb_redir_cap_ep_info_max_packet_size, usb_redir_cap_64bits_ids,
                  usb_redir_cap_32bits_bulk_length})
    usbredirparser_caps_set_cap(caps, cap);
  char version[] = "radbake-emulator boot ROM";
  usbredirparser_init(p, version, caps, USB_REDIR_CAPS_SIZE, usbredirparser_fl_usb_host);
  rom.parser = p;

  BootromExit exit = BootromExit::unplugged;
  for (;;) {  // until the peer hangs up, the model vanishes or reboots
    const bool unsent = usbredirparser_has_data_to_write(p) > 0;
    pollfd poll_fd{fd, static_cast<short>(POLLIN | (unsent ? POLLOUT : 0)), 0};
    if (::poll(&poll_fd, 1, 1000) < 0 && errno != EINTR) break;
    if (usbredirparser_do_read(p) == usbredirparser_read_parse_error) {
      std::fprintf(stderr, "radbake-emulator: boot ROM: usbredir: the peer sent a malformed packet\n");
      break;
    }
    if (rom.broken) break;
    if (rom.hello && !rom.announced) announce(rom);
    if (usbredirparser_has_data_to_write(p) > 0) usbredirparser_do_write(p);
    if (rom.vanished) {
      exit = BootromExit::vanished;
      break;
    }
    if (rom.reboot_acknowledged) {
      flush(rom);
      // The delay the host asked for (500 ms from radbake flash), at most 2 s here.
      std::this_thread::sleep_for(std::chrono::milliseconds(std::min<std::uint32_t>(model.reboot_delay_ms, 2000)));
      exit = BootromExit::rebooted;
      break;
    }
  }
  usbredirparser_destroy(p);
  return exit;
}

}  // namespace radbake::emulator
