#include "usb/fake_dcd.h"

#include <algorithm>

#include "usb/dcd.h"
#include "usb/usb_config.h"

namespace radbake::fw::usb {
namespace fake {
namespace {

constexpr std::size_t slot(std::uint8_t address) {
  return std::size_t{endpoint_number(address)} * 2 + (endpoint_is_in(address) ? 1 : 0);
}

void complete(std::uint8_t address, std::uint16_t moved) {
  DcdEvent e{};
  e.type = DcdEventType::xfer_complete;
  e.endpoint = address;
  e.length = moved;
  usbd_event(e);
}

}  // namespace

FakeController& controller() {
  static FakeController instance;
  return instance;
}

Endpoint& FakeController::endpoint(std::uint8_t address) { return endpoints_[slot(address)]; }

void FakeController::reset_controller() {
  endpoints_ = {};
  for (std::uint8_t ep0 : {std::uint8_t{0x00}, std::uint8_t{0x80}}) {
    endpoint(ep0).open = true;
    endpoint(ep0).max_packet = config::kMaxPacket0;
  }
  device_address = 0;
}

void FakeController::bus_reset() {
  reset_controller();
  DcdEvent e{};
  e.type = DcdEventType::bus_reset;
  usbd_event(e);
}

void FakeController::send_setup(const std::array<std::uint8_t, 8>& setup) {
  for (std::uint8_t ep0 : {std::uint8_t{0x00}, std::uint8_t{0x80}}) {
    Endpoint& e = endpoint(ep0);
    e.stalled = false;
    e.armed = false;
    e.toggle = 1;  // SETUP is DATA0; the data and status stages start at DATA1
  }
  DcdEvent e{};
  e.type = DcdEventType::setup_received;
  std::copy(setup.begin(), setup.end(), e.setup);
  usbd_event(e);
}

InPacket FakeController::in(std::uint8_t address) {
  Endpoint& e = endpoint(address);
  InPacket p;
  if (!e.open) return p;  // NAK
  if (e.stalled) {
    p.handshake = Handshake::stall;
    return p;
  }
  if (!e.armed) return p;
  const auto n = static_cast<std::uint16_t>(std::min<int>(e.max_packet, e.length - e.moved));
  p.handshake = Handshake::ack;
  p.bytes.assign(e.buffer + e.moved, e.buffer + e.moved + n);
  p.toggle = e.toggle;
  e.toggle ^= 1;
  e.moved = static_cast<std::uint16_t>(e.moved + n);
  if (e.moved == e.length || n < e.max_packet) {
    e.armed = false;
    complete(address, e.moved);
  }
  return p;
}

Handshake FakeController::out(std::uint8_t address, std::span<const std::uint8_t> bytes) {
  Endpoint& e = endpoint(address);
  if (e.stalled && e.open) return Handshake::stall;
  if (!e.open || !e.armed) return Handshake::nak;
  if (bytes.size() > e.max_packet || bytes.size() > std::size_t{e.length} - e.moved) return Handshake::stall;  // babble
  std::copy(bytes.begin(), bytes.end(), e.buffer + e.moved);
  e.toggle ^= 1;
  e.moved = static_cast<std::uint16_t>(e.moved + bytes.size());
  if (e.moved == e.length || bytes.size() < e.max_packet) {
    e.armed = false;
    complete(address, e.moved);
  }
  return Handshake::ack;
}

ControlResult FakeController::control(const std::array<std::uint8_t, 8>& setup, std::span<const std::uint8_t> out_data) {
  send_setup(setup);
  return finish_control(setup, out_data);
}

ControlResult FakeController::finish_control(const std::array<std::uint8_t, 8>& setup, std::span<const std::uint8_t> out_data) {
  ControlResult r;
  const bool device_to_host = (setup[0] & 0x80) != 0;
  const std::size_t length = setup[6] | std::size_t{setup[7]} << 8;
  if (length > 0 && device_to_host) {
    // A host reads until a short packet or wLength bytes, then sends the zero-length status OUT.
    for (std::size_t packets = 0; packets <= length / config::kMaxPacket0 + 1; ++packets) {
      const InPacket p = in(0x80);
      if (p.handshake == Handshake::stall) return r.stalled = true, r;
      if (p.handshake == Handshake::nak) return r.problem = "NAK in the data stage", r;
      r.data.insert(r.data.end(), p.bytes.begin(), p.bytes.end());
      r.ended_by_zlp = p.bytes.empty();
      if (r.data.size() > length) return r.problem = "more data than wLength", r;
      if (p.bytes.size() < config::kMaxPacket0 || r.data.size() == length) break;
    }
    const Handshake status = out(0x00, {});
    if (status == Handshake::stall) return r.stalled = true, r;
    if (status == Handshake::nak) r.problem = "NAK in the status stage";
    return r;
  }
  for (std::size_t at = 0; at < out_data.size(); at += config::kMaxPacket0) {
    const Handshake h = out(0x00, out_data.subspan(at, std::min<std::size_t>(config::kMaxPacket0, out_data.size() - at)));
    if (h == Handshake::stall) return r.stalled = true, r;
    if (h == Handshake::nak) return r.problem = "NAK in the data stage", r;
  }
  const InPacket status = in(0x80);
  if (status.handshake == Handshake::stall) return r.stalled = true, r;
  if (status.handshake == Handshake::nak) return r.problem = "NAK in the status stage", r;
  if (!status.bytes.empty()) r.problem = "data in the status stage";
  return r;
}

std::vector<std::uint8_t> FakeController::read_transfer(std::uint8_t address, std::vector<std::size_t>* sizes) {
  std::vector<std::uint8_t> bytes;
  for (int packets = 0; packets < 100000; ++packets) {
    const InPacket p = in(address);
    if (p.handshake != Handshake::ack) break;
    if (sizes != nullptr) sizes->push_back(p.bytes.size());
    bytes.insert(bytes.end(), p.bytes.begin(), p.bytes.end());
    if (p.bytes.size() < endpoint(address).max_packet) break;
  }
  return bytes;
}

bool FakeController::write_packets(std::uint8_t address, std::span<const std::uint8_t> bytes) {
  const std::size_t size = endpoint(address).max_packet;
  if (size == 0) return false;
  for (std::size_t at = 0; at < bytes.size(); at += size)
    if (out(address, bytes.subspan(at, std::min(size, bytes.size() - at))) != Handshake::ack) return false;
  return true;
}

std::array<std::uint8_t, 8> setup_packet(std::uint8_t request_type, std::uint8_t request, std::uint16_t value,
                                         std::uint16_t index, std::uint16_t length) {
  const auto lo = [](std::uint16_t v) { return static_cast<std::uint8_t>(v & 0xFF); };
  const auto hi = [](std::uint16_t v) { return static_cast<std::uint8_t>(v >> 8); };
  return {request_type, request, lo(value), hi(value), lo(index), hi(index), lo(length), hi(length)};
}

}  // namespace fake

// The dcd.h functions, acting on the one fake controller.
void dcd_init() {
  fake::controller().reset_controller();
  ++fake::controller().init_calls;
}

void dcd_connect() { fake::controller().connected = true; }

void dcd_set_address(uint8_t address) { fake::controller().device_address = address; }

bool dcd_edpt_open(uint8_t address, uint8_t transfer_type, uint16_t max_packet) {
  if (endpoint_number(address) == 0) return false;
  fake::Endpoint& e = fake::controller().endpoint(address);
  e = fake::Endpoint{};
  e.open = true;
  e.type = transfer_type;
  e.max_packet = max_packet;
  return true;
}

void dcd_edpt_close_all() {
  for (uint8_t n = 1; n < 16; ++n)
    for (uint8_t dir : {uint8_t{0}, kDirIn}) fake::controller().endpoint(static_cast<uint8_t>(n | dir)) = {};
}

bool dcd_edpt_xfer(uint8_t address, uint8_t* buffer, uint16_t length) {
  fake::Endpoint& e = fake::controller().endpoint(address);
  if (!e.open || e.armed || (length > 0 && buffer == nullptr)) {
    ++fake::controller().refused_xfers;
    return false;
  }
  e.armed = true;
  e.buffer = buffer;
  e.length = length;
  e.moved = 0;
  return true;
}

void dcd_edpt_stall(uint8_t address) { fake::controller().endpoint(address).stalled = true; }

void dcd_edpt_clear_stall(uint8_t address) {
  fake::Endpoint& e = fake::controller().endpoint(address);
  e.stalled = false;
  e.toggle = 0;
}

}  // namespace radbake::fw::usb
