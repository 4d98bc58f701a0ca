// A fake USB device controller for the stack's unit tests: it implements dcd.h the way a chip's
// controller behaves (packets of max-packet size, NAK while nothing is armed, STALL while halted,
// data toggles), and plays the host's side of the bus: SETUP, IN and OUT tokens, and whole
// control transfers as a host's stack runs them. One instance, since dcd.h is free functions.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace radbake::fw::usb::fake {

enum class Handshake { ack, nak, stall };

struct InPacket {
  Handshake handshake = Handshake::nak;
  std::vector<std::uint8_t> bytes;
  std::uint8_t toggle = 0;  // DATA0 or DATA1, for an ack
};

struct ControlResult {
  bool stalled = false;            // in any stage
  std::vector<std::uint8_t> data;  // the IN data stage
  bool ended_by_zlp = false;       // the data stage's last packet was zero-length
  std::string problem;             // a protocol violation by the device, empty if none
};

struct Endpoint {
  bool open = false;
  std::uint8_t type = 0;
  std::uint16_t max_packet = 0;
  bool stalled = false;
  std::uint8_t toggle = 0;  // the toggle of the next packet
  bool armed = false;
  std::uint8_t* buffer = nullptr;
  std::uint16_t length = 0;
  std::uint16_t moved = 0;
};

class FakeController {
 public:
  // The controller's side, as the stack left it.
  Endpoint& endpoint(std::uint8_t address);
  bool connected = false;
  int init_calls = 0;
  std::uint8_t device_address = 0;  // as dcd_set_address last set it
  int refused_xfers = 0;            // dcd_edpt_xfer calls on a closed or busy endpoint
  void reset_controller();          // dcd_init's work: everything closed, EP0 open, address 0

  // The host's side.
  void bus_reset();
  void send_setup(const std::array<std::uint8_t, 8>& setup);
  InPacket in(std::uint8_t endpoint);
  Handshake out(std::uint8_t endpoint, std::span<const std::uint8_t> bytes);
  // SETUP, data stage and status stage, as a host runs a control transfer.
  ControlResult control(const std::array<std::uint8_t, 8>& setup, std::span<const std::uint8_t> out_data = {});
  // The rest of a control transfer whose SETUP went out with send_setup.
  ControlResult finish_control(const std::array<std::uint8_t, 8>& setup, std::span<const std::uint8_t> out_data = {});
  // IN tokens until a short packet (the transfer's end) or a NAK; the packets' sizes in `sizes`.
  std::vector<std::uint8_t> read_transfer(std::uint8_t endpoint, std::vector<std::size_t>* sizes = nullptr);
  // The bytes as OUT packets of the endpoint's size; false at the first packet not acked.
  bool write_packets(std::uint8_t endpoint, std::span<const std::uint8_t> bytes);

 private:
  std::array<Endpoint, 32> endpoints_{};
};

FakeController& controller();

// wValue, wIndex and wLength little-endian after bmRequestType and bRequest.
std::array<std::uint8_t, 8> setup_packet(std::uint8_t request_type, std::uint8_t request, std::uint16_t value,
                                         std::uint16_t index, std::uint16_t length);

}  // namespace radbake::fw::usb::fake
