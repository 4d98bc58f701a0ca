#include "usb/vendor_class.h"

#include "usb/byte_queue.h"
#include "usb/class_driver.h"
#include "usb/usb_config.h"
#include "usb/usbd.h"

namespace radbake::fw::usb {
namespace {

struct Vendor {
  ByteQueue<config::kRxQueueBytes> rx;
  ByteQueue<config::kTxQueueBytes> tx;
  uint8_t out_packet[config::kMaxPacket];
  uint8_t in_chunk[config::kBulkInChunk];
  bool out_armed;
  bool in_busy;
  bool ended_on_boundary;  // the last IN transfer filled its last packet: the host waits for more
  uint32_t dropped;
};

Vendor g_vendor;

// OUT is armed only while the queue can take a whole packet; until then the controller NAKs.
void arm_out() {
  if (g_vendor.out_armed || g_vendor.rx.space() < config::kMaxPacket) return;
  g_vendor.out_armed = usbd_xfer(config::kBulkOut, g_vendor.out_packet, config::kMaxPacket);
}

// Sends the next chunk, or ends the transfer with a zero-length packet when the last chunk was a
// multiple of the packet size and nothing follows (a host reading more would otherwise wait).
void send_next() {
  if (g_vendor.in_busy) return;
  const size_t n = g_vendor.tx.pop(g_vendor.in_chunk, sizeof g_vendor.in_chunk);
  if (n == 0 && !g_vendor.ended_on_boundary) return;
  g_vendor.in_busy = usbd_xfer(config::kBulkIn, g_vendor.in_chunk, static_cast<uint16_t>(n));
  g_vendor.ended_on_boundary = n > 0 && n % config::kMaxPacket == 0;
}

}  // namespace

// In place, field by field: `g_vendor = Vendor{}` would build the queues as a temporary on the
// stack first (the RP2040's stack bound caught it). The counter survives a reset.
void vendor_reset() {
  g_vendor.rx.clear();
  g_vendor.tx.clear();
  g_vendor.out_armed = false;
  g_vendor.in_busy = false;
  g_vendor.ended_on_boundary = false;
}

void vendor_open() {
  arm_out();
  send_next();
}

void vendor_xfer_done(uint8_t endpoint, uint16_t length) {
  if (endpoint == config::kBulkOut) {
    g_vendor.out_armed = false;
    g_vendor.rx.push(g_vendor.out_packet, length < config::kMaxPacket ? length : config::kMaxPacket);
    arm_out();
  } else {
    g_vendor.in_busy = false;
    send_next();
  }
}

size_t vendor_read(uint8_t* out, size_t capacity) {
  const size_t n = g_vendor.rx.pop(out, capacity);
  arm_out();
  return n;
}

size_t vendor_write(const uint8_t* bytes, size_t length) {
  const size_t n = usbd_configured() ? g_vendor.tx.push(bytes, length) : 0;  // no host: nobody to send to
  g_vendor.dropped += static_cast<uint32_t>(length - n);
  send_next();
  return n;
}

uint32_t vendor_dropped_bytes() { return g_vendor.dropped; }

}  // namespace radbake::fw::usb
