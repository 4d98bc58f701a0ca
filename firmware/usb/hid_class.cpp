#include "usb/hid_class.h"

#include "radbake/protocol/hid_report.h"
#include "usb/byte_queue.h"
#include "usb/class_driver.h"
#include "usb/usb_config.h"
#include "usb/usbd.h"

namespace radbake::fw::usb {
namespace {

using protocol::kHidReportBytes;
using protocol::kHidReportPayloadMax;
constexpr uint8_t kReportTypeInput = 1;

struct Hid {
  ByteQueue<config::kRxQueueBytes> rx;
  ByteQueue<config::kTxQueueBytes> tx;
  uint8_t out_report[kHidReportBytes];
  uint8_t in_report[kHidReportBytes];
  bool out_armed;
  bool in_busy;
  uint8_t idle_rate;  // SET_IDLE's, in 4 ms units; kept for GET_IDLE (reports go only on data)
  uint32_t malformed;
  uint32_t dropped;
};

Hid g_hid;

void arm_out() {
  if (g_hid.out_armed || g_hid.rx.space() < kHidReportPayloadMax) return;
  g_hid.out_armed = usbd_xfer(config::kHidOut, g_hid.out_report, kHidReportBytes);
}

void send_next() {
  if (g_hid.in_busy || g_hid.tx.size() == 0) return;
  const size_t n = g_hid.tx.pop(g_hid.in_report + protocol::kHidReportStreamOffset, kHidReportPayloadMax);
  protocol::finish_hid_report(g_hid.in_report, n);
  g_hid.in_busy = usbd_xfer(config::kHidIn, g_hid.in_report, kHidReportBytes);
}

// One OUT report: its stream bytes into the queue, or counted as malformed.
void take_report(uint16_t received) {
  const protocol::HidReportView report = protocol::decode_hid_report(g_hid.out_report, received);
  switch (report.status) {
    case protocol::HidReportStatus::payload:
      g_hid.rx.push(report.payload, report.length);  // fits: armed only with a report's room free
      break;
    case protocol::HidReportStatus::empty: break;  // padding or keep-alive
    case protocol::HidReportStatus::bad_length:
    case protocol::HidReportStatus::truncated: ++g_hid.malformed; break;
  }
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
    take_report(length < kHidReportBytes ? length : static_cast<uint16_t>(kHidReportBytes));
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
      if (!is_in(s) || s.value != (kReportTypeInput << 8) || capacity < kHidReportBytes) return kStall;
      protocol::finish_hid_report(buffer, 0);
      return {true, static_cast<uint16_t>(kHidReportBytes)};
    case request::hid_set_idle:
      if (is_in(s) || s.length != 0) return kStall;
      g_hid.idle_rate = static_cast<uint8_t>(s.value >> 8);
      return {true, 0};
    case request::hid_get_idle:
      if (!is_in(s) || capacity < 1) return kStall;
      buffer[0] = g_hid.idle_rate;
      return {true, 1};
    default: return kStall;  // no boot protocol; OUT reports come on the interrupt endpoint, not SET_REPORT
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
