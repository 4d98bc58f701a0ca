#include "usb/hid_class.h"

#include "usb/byte_queue.h"
#include "usb/class_driver.h"
#include "usb/usb_config.h"
#include "usb/usbd.h"

namespace radbake::fw::usb {
namespace {

constexpr size_t kReportBytes = config::kMaxPacket;
constexpr size_t kReportPayloadMax = kReportBytes - 1;
constexpr uint8_t kReportTypeInput = 1;

struct Hid {
  ByteQueue<config::kRxQueueBytes> rx;
  ByteQueue<config::kTxQueueBytes> tx;
  uint8_t out_report[kReportBytes];
  uint8_t in_report[kReportBytes];
  bool out_armed;
  bool in_busy;
  uint8_t idle_rate;  // SET_IDLE's, in 4 ms units; kept for GET_IDLE (reports go only on data)
  uint32_t malformed;
  uint32_t dropped;
};

Hid g_hid;

void arm_out() {
  if (g_hid.out_armed || g_hid.rx.space() < kReportPayloadMax) return;
  g_hid.out_armed = usbd_xfer(config::kHidOut, g_hid.out_report, kReportBytes);
}

void send_next() {
  if (g_hid.in_busy || g_hid.tx.size() == 0) return;
  const size_t n = g_hid.tx.pop(g_hid.in_report + 1, kReportPayloadMax);
  g_hid.in_report[0] = static_cast<uint8_t>(n);
  for (size_t k = 1 + n; k < kReportBytes; ++k) g_hid.in_report[k] = 0;
  g_hid.in_busy = usbd_xfer(config::kHidIn, g_hid.in_report, kReportBytes);
}

// One OUT report: its stream bytes into the queue, or counted as malformed.
void take_report(uint16_t received) {
  if (received == 0) {
    ++g_hid.malformed;
    return;
  }
  const uint8_t length = g_hid.out_report[0];
  if (length == 0) return;  // padding or keep-alive
  if (length > kReportPayloadMax || 1u + length > received) {
    ++g_hid.malformed;
    return;
  }
  g_hid.rx.push(g_hid.out_report + 1, length);  // fits: armed only with a report's room free
}

}  // namespace

// In place, field by field: `g_hid = Hid{}` would build the 9 KiB of queues as a temporary on the
// stack first (the RP2040's stack bound caught it). The counters survive a reset.
void hid_reset() {
  g_hid.rx.clear();
  g_hid.tx.clear();
  g_hid.out_armed = false;
  g_hid.in_busy = false;
  g_hid.idle_rate = 0;
}

void hid_open() {
  arm_out();
  send_next();
}

void hid_xfer_done(uint8_t endpoint, uint16_t length) {
  if (endpoint == config::kHidOut) {
    g_hid.out_armed = false;
    take_report(length < kReportBytes ? length : static_cast<uint16_t>(kReportBytes));
    arm_out();
  } else {
    g_hid.in_busy = false;
    send_next();
  }
}

ControlAnswer hid_control_request(const SetupPacket& s, uint8_t* buffer, size_t capacity) {
  switch (s.request) {
    case request::hid_get_report:
      // Reports travel on the interrupt endpoint; polled here, the device has nothing to say: an
      // empty input report, which the host's framing skips.
      if (!is_in(s) || s.value != (kReportTypeInput << 8) || capacity < kReportBytes) return kStall;
      for (size_t k = 0; k < kReportBytes; ++k) buffer[k] = 0;
      return {true, static_cast<uint16_t>(kReportBytes)};
    case request::hid_set_idle:
      if (is_in(s) || s.length != 0) return kStall;
      g_hid.idle_rate = static_cast<uint8_t>(s.value >> 8);
      return {true, 0};
    case request::hid_get_idle:
      if (!is_in(s) || capacity < 1) return kStall;
      buffer[0] = g_hid.idle_rate;
      return {true, 1};
    default:
      return kStall;  // no boot protocol; OUT reports come on the interrupt endpoint, not SET_REPORT
  }
}

size_t hid_read(uint8_t* out, size_t capacity) {
  const size_t n = g_hid.rx.pop(out, capacity);
  arm_out();
  return n;
}

size_t hid_write(const uint8_t* bytes, size_t length) {
  const size_t n = usbd_configured() ? g_hid.tx.push(bytes, length) : 0;  // no host: nobody to send to
  g_hid.dropped += static_cast<uint32_t>(length - n);
  send_next();
  return n;
}

uint32_t hid_malformed_reports() { return g_hid.malformed; }
uint32_t hid_dropped_bytes() { return g_hid.dropped; }

}  // namespace radbake::fw::usb
