// The device-controller driver (firmware/usb/dcd.h) for the RP2040's USB controller (datasheet
// 4.1), polled: dcd_poll (dcd_rp2040.h) reads the interrupt status and turns each cause into a usbd_event.
//
// Each endpoint has one 64-byte buffer in the controller's dual-port RAM and a buffer-control
// word that hands it to the controller (AVAILABLE) with the packet's length and data PID; the
// controller hands it back and sets the endpoint's bit in BUFF_STATUS. A transfer longer than a
// packet is moved one packet at a time, here, between the caller's buffer and the DPRAM. The
// controller does not track data toggles itself: each endpoint's next PID is kept below and
// flipped after every packet (DATA1 first on EP0 after a SETUP, DATA0 after open or clear-halt).
#include <stddef.h>

#include "dcd_rp2040.h"
#include "rp2040_usb.h"
#include "usb/dcd.h"
#include "usb/usb_config.h"

namespace radbake::fw::usb {
namespace {

using namespace rp2040;

// The highest endpoint number the configuration uses, plus one (usb_config.h numbers them 1, 2).
constexpr uint8_t kEndpointNumbers = 3;
static_assert(endpoint_number(config::kBulkOut) < kEndpointNumbers && endpoint_number(config::kBulkIn) < kEndpointNumbers &&
                  endpoint_number(config::kHidOut) < kEndpointNumbers && endpoint_number(config::kHidIn) < kEndpointNumbers,
              "every endpoint of usb_config.h needs a slot here");

struct Endpoint {
  uint8_t* buffer;     // the caller's, until the transfer completes
  uint16_t length;     // asked for
  uint16_t moved;      // so far
  uint16_t in_flight;  // bytes of the IN packet the controller holds
  uint16_t max_packet;
  uint16_t dpram;  // its buffer's offset in the DPRAM
  bool open;
  bool busy;
  bool stalled;
  bool data1;  // the PID of its next packet
};

struct Controller {
  Endpoint endpoints[kEndpointNumbers][2];  // [number][1 for IN]
  uint16_t next_free;                       // DPRAM offset of the next data endpoint's buffer
};

Controller g_usb;

volatile uint32_t& usb_reg(uint32_t offset) { return reg(kUsbRegs + offset); }
volatile uint8_t* dpram(uint32_t offset) { return reinterpret_cast<volatile uint8_t*>(kUsbDpram + offset); }
volatile uint32_t& buffer_control(uint8_t number, bool in) {
  return reg(kUsbDpram + kDpramBufCtrl + number * 8u + (in ? 0u : 4u));
}
volatile uint32_t& endpoint_control(uint8_t number, bool in) {
  return reg(kUsbDpram + kDpramEpCtrl + (number - 1u) * 8u + (in ? 0u : 4u));  // EP0 has none
}
uint32_t buff_status_bit(uint8_t number, bool in) { return 1u << (2u * number + (in ? 0u : 1u)); }

Endpoint* find(uint8_t address) {
  const uint8_t number = endpoint_number(address);
  if (number >= kEndpointNumbers) return nullptr;
  return &g_usb.endpoints[number][endpoint_is_in(address) ? 1 : 0];
}

// AVAILABLE hands the buffer to the controller, which runs on clk_usb (48 MHz) while the CPU
// runs on clk_sys (125 MHz): the datasheet (USB chapter, buffer control) asks for the other
// fields to be written first and AVAILABLE a few clk_usb cycles later, so the controller never
// sees half a word.
void hand_over(volatile uint32_t& control, uint32_t value) {
  control = value;
  asm volatile("nop\n nop\n nop\n nop\n nop\n nop\n nop\n nop\n nop\n nop\n nop\n nop\n" ::: "memory");
  control = value | kBufAvailable;
}

// Gives the controller the transfer's next packet: data to send, or room to receive.
void start_packet(Endpoint& e, uint8_t number, bool in) {
  const uint16_t left = static_cast<uint16_t>(e.length - e.moved);
  const uint16_t n = left < e.max_packet ? left : e.max_packet;
  uint32_t value = n | (e.data1 ? kBufData1 : 0u);
  if (in) {
    volatile uint8_t* out = dpram(e.dpram);
    for (uint16_t k = 0; k < n; ++k) out[k] = e.buffer[e.moved + k];
    e.in_flight = n;
    value |= kBufFull;
  }
  hand_over(buffer_control(number, in), value);
}

void complete(Endpoint& e, uint8_t address) {
  e.busy = false;
  DcdEvent event{};
  event.type = DcdEventType::xfer_complete;
  event.endpoint = address;
  event.length = e.moved;
  usbd_event(event);
}

// A packet of this endpoint's transfer has gone (IN) or arrived (OUT).
void packet_done(uint8_t number, bool in) {
  Endpoint& e = g_usb.endpoints[number][in ? 1 : 0];
  if (!e.busy) return;  // dropped since (reset, SETUP, close)
  e.data1 = !e.data1;
  uint16_t packet = e.in_flight;
  if (!in) {
    packet = static_cast<uint16_t>(buffer_control(number, false) & kBufLengthMask);
    const uint16_t room = static_cast<uint16_t>(e.length - e.moved);
    const uint16_t n = packet < room ? packet : room;
    const volatile uint8_t* from = dpram(e.dpram);
    for (uint16_t k = 0; k < n; ++k) e.buffer[e.moved + k] = from[k];
    e.moved = static_cast<uint16_t>(e.moved + n);
  } else {
    e.moved = static_cast<uint16_t>(e.moved + packet);
  }
  // IN ends once every byte has gone (one packet at least); OUT also at a short packet.
  const bool ended = e.moved >= e.length || packet < e.max_packet;
  const uint8_t address = static_cast<uint8_t>(number | (in ? kDirIn : 0u));
  if (ended) complete(e, address);
  else if (!e.stalled)  // a halted endpoint resumes its transfer when the halt is cleared
    start_packet(e, number, in);
}

void reset_endpoint(Endpoint& e) {
  e.busy = false;
  e.stalled = false;
  e.data1 = false;
  e.moved = e.length = e.in_flight = 0;
}

void reset_ep0() {
  for (int in = 0; in < 2; ++in) {
    Endpoint& e = g_usb.endpoints[0][in];
    reset_endpoint(e);
    e.open = true;
    e.max_packet = config::kMaxPacket0;
    e.dpram = kDpramEp0Buffer;  // one buffer for both directions: a control transfer uses one at a time
    e.data1 = true;             // after SETUP (DATA0), data and status stages start on DATA1
    buffer_control(0, in != 0) = 0;
  }
  usb_reg(kUsbEpStallArm) = 0;
  usb_reg(kUsbBuffStatus) = buff_status_bit(0, true) | buff_status_bit(0, false);
}

void on_bus_reset() {
  usb_reg(kUsbSieStatus) = kSieStatusBusReset;  // write-1-to-clear
  usb_reg(kUsbAddrEndp) = 0;
  dcd_edpt_close_all();
  reset_ep0();
  DcdEvent event{};
  event.type = DcdEventType::bus_reset;
  usbd_event(event);
}

void on_setup() {
  usb_reg(kUsbSieStatus) = kSieStatusSetupRec;
  reset_ep0();  // the controller has already cleared EP_STALL_ARM; any EP0 transfer is void
  DcdEvent event{};
  event.type = DcdEventType::setup_received;
  const volatile uint8_t* setup = dpram(kDpramSetup);
  for (uint8_t k = 0; k < kSetupBytes; ++k) event.setup[k] = setup[k];
  usbd_event(event);
}

void on_buffers() {
  const uint32_t done = usb_reg(kUsbBuffStatus);
  for (uint8_t number = 0; number < kEndpointNumbers; ++number) {
    for (int in = 1; in >= 0; --in) {
      const uint32_t bit = buff_status_bit(number, in != 0);
      if ((done & bit) == 0) continue;
      usb_reg(kUsbBuffStatus) = bit;  // cleared before the next packet can set it again
      packet_done(number, in != 0);
    }
  }
}

}  // namespace

void dcd_init() {
  g_usb = Controller{};
  for (uint32_t k = 0; k < kUsbDpramBytes; k += 4) reg(kUsbDpram + k) = 0;
  usb_reg(kUsbMuxing) = kMuxingToPhy | kMuxingSoftCon;
  // The Pico routes VBUS to no pin the controller sees (GPIO24 is a plain input): tell it the
  // bus is powered, as a bus-powered device always is while it runs.
  usb_reg(kUsbPwr) = kPwrVbusDetect | kPwrVbusDetectOverrideEn;
  usb_reg(kUsbMainCtrl) = kMainCtrlControllerEn;
  usb_reg(kUsbSieCtrl) = kSieCtrlEp0Int1Buf;
  usb_reg(kUsbInte) = kIntBuffStatus | kIntBusReset | kIntSetupReq;
  // Enabled in the NVIC, masked by PRIMASK: never taken, it still ends the main loop's WFI.
  reg(kNvicIser) = 1u << kUsbIrq;
  reset_ep0();
  g_usb.next_free = kDpramFirstFree;
}

void dcd_connect() { reg(kUsbRegs + kAliasSet + kUsbSieCtrl) = kSieCtrlPullupEn; }

void dcd_set_address(uint8_t address) { usb_reg(kUsbAddrEndp) = address & 0x7Fu; }

bool dcd_edpt_open(uint8_t address, uint8_t transfer_type, uint16_t max_packet) {
  const uint8_t number = endpoint_number(address);
  const bool in = endpoint_is_in(address);
  Endpoint* e = find(address);
  if (number == 0 || e == nullptr || max_packet == 0 || max_packet > 64) return false;
  if (e->dpram == 0) {  // a buffer for this endpoint until close_all
    if (g_usb.next_free + 64u > kUsbDpramBytes) return false;
    e->dpram = g_usb.next_free;
    g_usb.next_free = static_cast<uint16_t>(g_usb.next_free + 64u);
  }
  reset_endpoint(*e);
  e->open = true;
  e->max_packet = max_packet;
  buffer_control(number, in) = 0;
  usb_reg(kUsbBuffStatus) = buff_status_bit(number, in);
  endpoint_control(number, in) = kEpCtrlEnable | kEpCtrlIntPerBuffer | (uint32_t{transfer_type} << kEpCtrlTypeShift) | e->dpram;
  return true;
}

void dcd_edpt_close_all() {
  for (uint8_t number = 1; number < kEndpointNumbers; ++number) {
    for (int in = 0; in < 2; ++in) {
      endpoint_control(number, in != 0) = 0;
      buffer_control(number, in != 0) = 0;
      usb_reg(kUsbBuffStatus) = buff_status_bit(number, in != 0);  // no stale completion after this
      g_usb.endpoints[number][in] = Endpoint{};
    }
  }
  g_usb.next_free = kDpramFirstFree;
}

bool dcd_edpt_xfer(uint8_t address, uint8_t* buffer, uint16_t length) {
  Endpoint* e = find(address);
  if (e == nullptr || !e->open || e->busy) return false;
  e->buffer = buffer;
  e->length = length;
  e->moved = 0;
  e->busy = true;
  if (!e->stalled) start_packet(*e, endpoint_number(address), endpoint_is_in(address));  // else: when cleared
  return true;
}

void dcd_edpt_stall(uint8_t address) {
  Endpoint* e = find(address);
  if (e == nullptr) return;
  const uint8_t number = endpoint_number(address);
  const bool in = endpoint_is_in(address);
  e->stalled = true;
  // EP0 stalls only with EP_STALL_ARM set too (the controller clears it at the next SETUP).
  if (number == 0) reg(kUsbRegs + kAliasSet + kUsbEpStallArm) = in ? 1u : 2u;
  buffer_control(number, in) = kBufStall;
}

void dcd_edpt_clear_stall(uint8_t address) {
  Endpoint* e = find(address);
  if (e == nullptr) return;
  const uint8_t number = endpoint_number(address);
  const bool in = endpoint_is_in(address);
  if (number == 0) reg(kUsbRegs + kAliasClear + kUsbEpStallArm) = in ? 1u : 2u;
  e->stalled = false;
  e->data1 = false;
  buffer_control(number, in) = 0;
  // A transfer armed before or during the halt goes out again from its current packet, now DATA0.
  if (e->busy) start_packet(*e, number, in);
}

}  // namespace radbake::fw::usb

namespace radbake::fw::usb::rp2040 {

void dcd_poll() {
  const uint32_t causes = reg(kUsbRegs + kUsbInts);
  // In the order they happened on the bus: a reset voids everything before it; a packet that
  // ended a control transfer's status stage comes before the next SETUP.
  if ((causes & kIntBusReset) != 0) usb::on_bus_reset();
  if ((causes & kIntBuffStatus) != 0) usb::on_buffers();
  if ((causes & kIntSetupReq) != 0) usb::on_setup();
}

void dcd_wait() {
  // Clear the wake-up left by events already handled, look once more, then sleep: an event in
  // between sets the pending bit again and WFI returns at once.
  reg(kNvicIcpr) = 1u << kUsbIrq;
  if (reg(kUsbRegs + kUsbInts) != 0) return;
  asm volatile("wfi" ::: "memory");
}

}  // namespace radbake::fw::usb::rp2040
