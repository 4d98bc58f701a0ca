// The device core: EP0's control transfers and chapter 9's standard requests.
#include "usb/usbd.h"

#include "usb/class_driver.h"
#include "usb/dcd.h"
#include "usb/usb_config.h"

namespace radbake::fw::usb {
namespace {

enum class Ep0 : uint8_t {
  idle,
  data_in,     // the answer is going out
  zlp_in,      // a zero-length packet ends an answer shorter than asked and a multiple of 64
  status_out,  // waiting for the host's zero-length OUT
  status_in,   // our zero-length IN acknowledges a request without data
};

struct Device {
  UsbIdentity identity;
  bool configured;
  uint8_t address;
  uint8_t pending_address;
  bool address_pending;  // SET_ADDRESS takes effect after its status stage
  bool halted[kEndpointCount];
  Ep0 ep0;
  bool zlp_after_data;
  uint8_t control[config::kControlBufferBytes];
};

Device g_device;

constexpr uint8_t kEp0Out = 0x00;
constexpr uint8_t kEp0In = 0x80;

ControlAnswer answer_bytes(size_t length) {
  if (length == 0) return kStall;  // the descriptor did not fit or does not exist
  return {true, static_cast<uint16_t>(length)};
}

ControlAnswer answer_status(uint8_t first) {
  g_device.control[0] = first;
  g_device.control[1] = 0;
  return {true, 2};
}

constexpr ControlAnswer kNoData{true, 0};

void forget_configuration() {
  g_device.configured = false;
  for (bool& h : g_device.halted) h = false;
  vendor_reset();
  hid_reset();
  reset_cancel();
}

ControlAnswer set_configuration(uint8_t value) {
  if (value != 0 && value != kConfigurationValue) return kStall;
  dcd_edpt_close_all();
  forget_configuration();
  if (value == 0) return kNoData;
  for (const EndpointInfo& e : kEndpoints)
    if (!dcd_edpt_open(e.address, e.transfer_type, e.max_packet)) return kStall;
  g_device.configured = true;
  vendor_open();
  hid_open();
  return kNoData;
}

ControlAnswer get_descriptor(const SetupPacket& s) {
  const uint8_t type = static_cast<uint8_t>(s.value >> 8);
  const uint8_t index = static_cast<uint8_t>(s.value & 0xFF);
  uint8_t* out = g_device.control;
  const size_t capacity = sizeof g_device.control;
  switch (type) {
    case descriptor::device: return index == 0 ? answer_bytes(device_descriptor(g_device.identity, out, capacity)) : kStall;
    case descriptor::configuration: return index == 0 ? answer_bytes(configuration_descriptor(out, capacity)) : kStall;
    case descriptor::string:
      // The language id in wIndex is not checked: there is one language, and hosts vary.
      return answer_bytes(string_descriptor(g_device.identity, index, out, capacity));
    default:
      // device_qualifier and other_speed_configuration included: a full-speed-only device stalls
      // them (USB 2.0, 9.6.2), which tells the host there is no high-speed mode.
      return kStall;
  }
}

ControlAnswer device_request(const SetupPacket& s) {
  switch (s.request) {
    case request::get_status:
      return is_in(s) && s.value == 0 && s.index == 0 ? answer_status(0) : kStall;  // bus powered, no wakeup
    case request::set_address:
      if (is_in(s) || s.value > 127 || s.index != 0 || s.length != 0) return kStall;
      g_device.pending_address = static_cast<uint8_t>(s.value);
      g_device.address_pending = true;
      return kNoData;
    case request::get_descriptor: return is_in(s) ? get_descriptor(s) : kStall;
    case request::get_configuration:
      if (!is_in(s) || s.value != 0 || s.index != 0) return kStall;
      g_device.control[0] = g_device.configured ? kConfigurationValue : 0;
      return {true, 1};
    case request::set_configuration:
      if (is_in(s) || s.index != 0 || s.length != 0 || s.value > 0xFF) return kStall;
      return set_configuration(static_cast<uint8_t>(s.value));
    default: return kStall;  // no remote wakeup or test mode to set, no descriptors to write
  }
}

ControlAnswer interface_request(const SetupPacket& s) {
  const uint16_t interface = s.index;  // the high byte must be 0
  if (interface >= kInterfaceCount) return kStall;
  switch (s.request) {
    case request::get_status: return is_in(s) && g_device.configured && s.value == 0 ? answer_status(0) : kStall;
    case request::get_interface:
      if (!is_in(s) || !g_device.configured || s.value != 0) return kStall;
      g_device.control[0] = 0;  // the only alternate setting
      return {true, 1};
    case request::set_interface:
      if (is_in(s) || !g_device.configured || s.value != 0 || s.length != 0) return kStall;
      // Selecting a setting resets its endpoints' data toggles (USB 2.0, 9.1.1.5), as the host does.
      for (size_t k = 0; k < kEndpointCount; ++k) {
        if (kEndpoints[k].interface != interface) continue;
        dcd_edpt_clear_stall(kEndpoints[k].address);
        g_device.halted[k] = false;
      }
      return kNoData;
    case request::get_descriptor: {
      if (!is_in(s) || interface != config::kHidInterface || (s.value & 0xFF) != 0) return kStall;
      const uint8_t type = static_cast<uint8_t>(s.value >> 8);
      if (type == descriptor::hid) return answer_bytes(hid_descriptor(g_device.control, sizeof g_device.control));
      if (type == descriptor::hid_report) return answer_bytes(hid_report_descriptor(g_device.control, sizeof g_device.control));
      return kStall;
    }
    default: return kStall;
  }
}

ControlAnswer endpoint_request(const SetupPacket& s) {
  const uint16_t address = s.index;
  const bool ep0 = address == kEp0Out || address == kEp0In;
  const size_t slot = address <= 0xFF ? endpoint_slot(static_cast<uint8_t>(address)) : kEndpointCount;
  if (!ep0 && (slot == kEndpointCount || !g_device.configured)) return kStall;
  switch (s.request) {
    case request::get_status:
      if (!is_in(s) || s.value != 0) return kStall;
      return answer_status(!ep0 && g_device.halted[slot] ? 1 : 0);
    case request::clear_feature:
    case request::set_feature: {
      if (is_in(s) || s.value != feature::endpoint_halt || s.length != 0) return kStall;
      if (ep0) return s.request == request::clear_feature ? kNoData : kStall;  // EP0 stalls only per request
      const uint8_t e = static_cast<uint8_t>(address);
      const bool halt = s.request == request::set_feature;
      if (halt) dcd_edpt_stall(e);
      else dcd_edpt_clear_stall(e);  // also resets the toggle when it was not halted
      g_device.halted[slot] = halt;
      return kNoData;
    }
    default: return kStall;
  }
}

ControlAnswer answer(const SetupPacket& s) {
  const uint8_t kind = request_kind(s);
  const uint8_t who = recipient(s);
  if (kind == kind::standard) {
    if (who == to::device) return device_request(s);
    if (who == to::interface) return interface_request(s);
    if (who == to::endpoint) return endpoint_request(s);
    return kStall;
  }
  if (kind == kind::klass && who == to::interface && s.index == config::kHidInterface)
    return hid_control_request(s, g_device.control, sizeof g_device.control);
  if (kind == kind::klass && who == to::interface && s.index == config::kResetInterface) return reset_control_request(s);
  return kStall;  // no vendor requests
}

void stall_ep0() {
  g_device.ep0 = Ep0::idle;
  g_device.address_pending = false;
  dcd_edpt_stall(kEp0In);
  dcd_edpt_stall(kEp0Out);
}

void on_setup(const uint8_t (&bytes)[kSetupBytes]) {
  const SetupPacket s = parse_setup(bytes);
  g_device.ep0 = Ep0::idle;  // a SETUP ends whatever transfer was under way
  g_device.address_pending = false;
  reset_cancel();
  const ControlAnswer a = answer(s);
  // No request here takes a data stage from the host.
  if (!a.accepted || (!is_in(s) && s.length != 0) || a.length > sizeof g_device.control) return stall_ep0();
  if (is_in(s) && s.length > 0) {
    const uint16_t n = a.length < s.length ? a.length : s.length;
    g_device.zlp_after_data = n > 0 && n < s.length && n % config::kMaxPacket0 == 0;
    g_device.ep0 = Ep0::data_in;
    if (!dcd_edpt_xfer(kEp0In, g_device.control, n)) stall_ep0();
    return;
  }
  g_device.ep0 = Ep0::status_in;
  if (!dcd_edpt_xfer(kEp0In, g_device.control, 0)) stall_ep0();
}

void on_ep0_complete(uint8_t endpoint) {
  const Ep0 state = g_device.ep0;
  if (endpoint == kEp0In && (state == Ep0::data_in || state == Ep0::zlp_in)) {
    const bool zlp = state == Ep0::data_in && g_device.zlp_after_data;
    g_device.ep0 = zlp ? Ep0::zlp_in : Ep0::status_out;
    const bool armed = zlp ? dcd_edpt_xfer(kEp0In, g_device.control, 0) : dcd_edpt_xfer(kEp0Out, g_device.control, 0);
    if (!armed) stall_ep0();
  } else if (endpoint == kEp0In && state == Ep0::status_in) {
    g_device.ep0 = Ep0::idle;
    if (g_device.address_pending) {
      g_device.address_pending = false;
      g_device.address = g_device.pending_address;
      dcd_set_address(g_device.address);
    }
    reset_status_done();  // last: a reboot requested by this transfer leaves the bus now
  } else if (endpoint == kEp0Out && state == Ep0::status_out) {
    g_device.ep0 = Ep0::idle;
  }
  // Anything else is a completion the control state does not expect (a stale one): ignored.
}

void on_bus_reset() {
  forget_configuration();
  g_device.address = 0;
  g_device.address_pending = false;
  g_device.ep0 = Ep0::idle;
}

}  // namespace

void usbd_init(const UsbIdentity& identity) {
  g_device = Device{};
  g_device.identity = identity;
  forget_configuration();
  dcd_init();
  dcd_connect();
}

bool usbd_configured() { return g_device.configured; }

uint8_t usbd_address() { return g_device.address; }

bool usbd_xfer(uint8_t endpoint, uint8_t* buffer, uint16_t length) {
  return g_device.configured && dcd_edpt_xfer(endpoint, buffer, length);
}

void usbd_event(const DcdEvent& event) {
  switch (event.type) {
    case DcdEventType::bus_reset: on_bus_reset(); return;
    case DcdEventType::setup_received: on_setup(event.setup); return;
    case DcdEventType::xfer_complete:
      if (endpoint_number(event.endpoint) == 0) return on_ep0_complete(event.endpoint);
      if (!g_device.configured) return;  // a completion from before a reset or deconfiguration
      if (event.endpoint == config::kBulkOut || event.endpoint == config::kBulkIn)
        return vendor_xfer_done(event.endpoint, event.length);
      if (event.endpoint == config::kHidOut || event.endpoint == config::kHidIn)
        return hid_xfer_done(event.endpoint, event.length);
      return;
  }
}

}  // namespace radbake::fw::usb
