// dcd.h over usb-redir. The peer sends whole transfers (a control transfer with its SETUP and
// data, a bulk request for up to N bytes); a controller moves packets. So this file plays the
// bus between the two: it cuts each pending request into max-packet tokens against the transfer
// the stack armed on that endpoint, as a host controller would, and answers the request when it
// ends (a short packet or its full length), with the parser's id. Nothing armed is a NAK: the
// request waits. A stalled endpoint answers usb_redir_stall.
//
// Events reach the stack (usbd_event) only from here, at top level (the parser's callbacks run
// inside usbredir_service), never from inside a dcd_* call: the stack is not reentrant.
#include "usbredir_dcd.h"

#include <fcntl.h>
#include <poll.h>
#include <unistd.h>
#include <usbredirparser.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdarg>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <deque>
#include <vector>

#include "usb/dcd.h"
#include "usb/usb_spec.h"

namespace radbake::fw::usb {
namespace {

// usb-redir's endpoint index: OUT 0-15, IN 16-31 (its EP2I).
constexpr size_t kSlots = 32;
constexpr size_t slot(uint8_t address) { return (endpoint_is_in(address) ? 16u : 0u) + endpoint_number(address); }
constexpr uint8_t address_of(size_t s) { return static_cast<uint8_t>((s >= 16 ? kDirIn : 0) | (s & 0x0F)); }
constexpr size_t kEp0Out = 0, kEp0In = 16;
constexpr uint16_t kEp0MaxPacket = 64;

struct Endpoint {
  bool open = false;
  uint8_t type = usb_redir_type_invalid;
  uint16_t max_packet = 0;
  bool stalled = false;
  bool armed = false;
  uint8_t* buffer = nullptr;
  uint16_t length = 0;
  uint16_t moved = 0;
  // Interrupt IN: the peer asked us to poll it (start_interrupt_receiving), and a stall was sent.
  bool receiving = false;
  bool stall_reported = false;
};

// A bulk or interrupt request from the peer, waiting for the endpoint's transfers.
struct Request {
  uint64_t id;
  uint8_t endpoint;
  uint8_t type;
  uint32_t length;          // IN: the most the peer takes; OUT: the bytes it sent
  uint8_t* out = nullptr;   // OUT data, the parser's until usbredirparser_free_packet_data
  uint32_t done = 0;        // OUT bytes the device took
  std::vector<uint8_t> in;  // IN bytes the device sent
};

struct Bus {
  usbredirparser* parser = nullptr;
  int fd = -1;
  bool broken = false;
  bool peer_hello = false;
  bool connect_requested = false;
  bool announced = false;
  uint8_t address = 0;
  std::array<Endpoint, kSlots> endpoints{};
  std::array<std::deque<Request>, kSlots> pending{};
  uint64_t interrupt_id = 0;
  std::chrono::steady_clock::time_point last_poll{};
};

Bus g_bus;

// RADBAKE_USBREDIR_TRACE=1: one stderr line per data request, interrupt packet and endpoint arming,
// stamped with the wall clock (CLOCK_REALTIME, as QEMU's `-msg timestamp=on` and trace log), so a
// request's path through QEMU and the board can be followed in one timeline.
const bool g_trace = std::getenv("RADBAKE_USBREDIR_TRACE") != nullptr;

__attribute__((format(printf, 1, 2))) void trace(const char* format, ...) {
  if (!g_trace) return;
  timespec now{};
  ::clock_gettime(CLOCK_REALTIME, &now);
  std::fprintf(stderr, "usbredir-trace %lld.%06ld ", static_cast<long long>(now.tv_sec), now.tv_nsec / 1000);
  va_list arguments;
  va_start(arguments, format);
  std::vfprintf(stderr, format, arguments);
  va_end(arguments);
  std::fputc('\n', stderr);
}

enum class Token { ack, nak, stall, babble };

void complete(uint8_t address, uint16_t moved) {
  DcdEvent e{};
  e.type = DcdEventType::xfer_complete;
  e.endpoint = address;
  e.length = moved;
  usbd_event(e);
}

// One IN token: the armed transfer's next packet (at most `room` bytes, or babble) appended to
// `into`, and the transfer's completion when the packet ends it. `packet`: its size.
Token in_token(size_t s, std::vector<uint8_t>& into, size_t room, size_t& packet) {
  Endpoint& e = g_bus.endpoints[s];
  if (e.stalled) return Token::stall;
  if (!e.open || !e.armed) return Token::nak;
  const size_t n = std::min<size_t>(e.max_packet, e.length - e.moved);
  if (n > room) return Token::babble;
  into.insert(into.end(), e.buffer + e.moved, e.buffer + e.moved + n);
  e.moved = static_cast<uint16_t>(e.moved + n);
  packet = n;
  if (e.moved == e.length || n < e.max_packet) {
    e.armed = false;
    complete(address_of(s), e.moved);
  }
  return Token::ack;
}

// One OUT token carrying `n` bytes (at most the endpoint's max packet).
Token out_token(size_t s, const uint8_t* bytes, size_t n) {
  Endpoint& e = g_bus.endpoints[s];
  if (e.stalled) return Token::stall;
  if (!e.open || !e.armed) return Token::nak;
  if (n > static_cast<size_t>(e.length - e.moved)) return Token::babble;
  if (n > 0) std::memcpy(e.buffer + e.moved, bytes, n);
  e.moved = static_cast<uint16_t>(e.moved + n);
  if (e.moved == e.length || n < e.max_packet) {
    e.armed = false;
    complete(address_of(s), e.moved);
  }
  return Token::ack;
}

uint8_t status_of(Token t) {
  switch (t) {
    case Token::ack: return usb_redir_success;
    case Token::stall: return usb_redir_stall;
    case Token::babble: return usb_redir_babble;
    case Token::nak: break;
  }
  return usb_redir_timeout;  // a device that NAKs a control stage never answers it
}

struct ControlOutcome {
  uint8_t status = usb_redir_success;
  std::vector<uint8_t> data;  // the IN data stage
};

// A whole control transfer as a host runs it: SETUP, data stage, status stage. The stack answers
// each stage from inside the event that precedes it, so a stage with nothing armed has failed.
ControlOutcome control_transfer(const uint8_t (&setup)[kSetupBytes], const uint8_t* out_data, size_t out_length) {
  ControlOutcome r;
  for (size_t s : {kEp0Out, kEp0In}) g_bus.endpoints[s].armed = false, g_bus.endpoints[s].stalled = false;
  DcdEvent e{};
  e.type = DcdEventType::setup_received;
  std::memcpy(e.setup, setup, kSetupBytes);
  usbd_event(e);
  const SetupPacket p = parse_setup(setup);
  Token t = Token::ack;
  size_t packet = 0;
  if (is_in(p) && p.length > 0) {
    do {
      t = in_token(kEp0In, r.data, p.length - r.data.size(), packet);
    } while (t == Token::ack && packet == kEp0MaxPacket && r.data.size() < p.length);
    if (t == Token::ack) t = out_token(kEp0Out, nullptr, 0);
  } else {
    for (size_t at = 0; t == Token::ack && at < out_length; at += kEp0MaxPacket)
      t = out_token(kEp0Out, out_data + at, std::min<size_t>(kEp0MaxPacket, out_length - at));
    std::vector<uint8_t> status;
    if (t == Token::ack) t = in_token(kEp0In, status, 0, packet);
  }
  r.status = status_of(t);
  if (r.status != usb_redir_success) r.data.clear();
  return r;
}

ControlOutcome standard_request(uint8_t type, uint8_t request, uint16_t value, uint16_t index, uint16_t length) {
  const uint8_t setup[kSetupBytes] = {type,
                                      request,
                                      static_cast<uint8_t>(value),
                                      static_cast<uint8_t>(value >> 8),
                                      static_cast<uint8_t>(index),
                                      static_cast<uint8_t>(index >> 8),
                                      static_cast<uint8_t>(length),
                                      static_cast<uint8_t>(length >> 8)};
  return control_transfer(setup, nullptr, 0);
}

void fail(const char* why) {
  std::fprintf(stderr, "radbake-emulator: usbredir: %s\n", why);
  g_bus.broken = true;
}

// Announcing the device -----------------------------------------------------------------------

// What the peer is told about the device, read from its own descriptors through control
// transfers, as usbredirhost reads a real device's through libusb.
bool announce() {
  const ControlOutcome device = standard_request(0x80, request::get_descriptor, descriptor::device << 8, 0, 18);
  const ControlOutcome head = standard_request(0x80, request::get_descriptor, descriptor::configuration << 8, 0, 9);
  if (device.data.size() != 18 || head.data.size() != 9) return fail("the device's descriptors did not come back"), false;
  const uint16_t total = static_cast<uint16_t>(head.data[2] | head.data[3] << 8);
  const ControlOutcome config = standard_request(0x80, request::get_descriptor, descriptor::configuration << 8, 0, total);
  if (config.data.size() != total) return fail("the configuration descriptor came back short"), false;

  usb_redir_interface_info_header interfaces{};
  usb_redir_ep_info_header endpoints{};
  std::fill(std::begin(endpoints.type), std::end(endpoints.type), uint8_t{usb_redir_type_invalid});
  endpoints.type[kEp0Out] = endpoints.type[kEp0In] = usb_redir_type_control;
  endpoints.max_packet_size[kEp0Out] = endpoints.max_packet_size[kEp0In] = device.data[7];
  uint8_t interface = 0;
  for (size_t at = 0; at + 2 <= config.data.size() && config.data[at] >= 2; at += config.data[at]) {
    const uint8_t* d = &config.data[at];
    if (at + d[0] > config.data.size()) return fail("the configuration descriptor is malformed"), false;
    if (d[1] == descriptor::interface && d[0] >= 9 && d[3] == 0 && interfaces.interface_count < 32) {
      const uint32_t k = interfaces.interface_count++;
      interface = interfaces.interface[k] = d[2];
      interfaces.interface_class[k] = d[5];
      interfaces.interface_subclass[k] = d[6];
      interfaces.interface_protocol[k] = d[7];
    } else if (d[1] == descriptor::endpoint && d[0] >= 7) {
      const size_t s = slot(d[2]);
      endpoints.type[s] = d[3] & 0x03;
      endpoints.max_packet_size[s] = static_cast<uint16_t>(d[4] | d[5] << 8);
      endpoints.interval[s] = d[6];
      endpoints.interface[s] = interface;
    }
  }
  usb_redir_device_connect_header connect{};
  connect.speed = usb_redir_speed_full;
  connect.device_class = device.data[4];
  connect.device_subclass = device.data[5];
  connect.device_protocol = device.data[6];
  connect.vendor_id = static_cast<uint16_t>(device.data[8] | device.data[9] << 8);
  connect.product_id = static_cast<uint16_t>(device.data[10] | device.data[11] << 8);
  connect.device_version_bcd = static_cast<uint16_t>(device.data[12] | device.data[13] << 8);
  // The order usb-redir asks for: what the interfaces and endpoints are, then the connect.
  usbredirparser_send_interface_info(g_bus.parser, &interfaces);
  usbredirparser_send_ep_info(g_bus.parser, &endpoints);
  usbredirparser_send_device_connect(g_bus.parser, &connect);
  return true;
}

// Data requests ------------------------------------------------------------------------------

void answer(Request& r, uint8_t status) {
  const bool in = endpoint_is_in(r.endpoint);
  const uint32_t length = in ? static_cast<uint32_t>(r.in.size()) : r.done;
  trace("answer id %llu ep %02x type %u status %u length %u", static_cast<unsigned long long>(r.id), r.endpoint, r.type, status,
        length);
  uint8_t* data = in && !r.in.empty() ? r.in.data() : nullptr;
  const int data_length = in ? static_cast<int>(r.in.size()) : 0;
  if (r.type == usb_redir_type_bulk) {
    usb_redir_bulk_packet_header h{};
    h.endpoint = r.endpoint;
    h.status = status;
    h.length = static_cast<uint16_t>(length);
    h.length_high = static_cast<uint16_t>(length >> 16);
    usbredirparser_send_bulk_packet(g_bus.parser, r.id, &h, data, data_length);
  } else {
    usb_redir_interrupt_packet_header h{};
    h.endpoint = r.endpoint;
    h.status = status;
    h.length = static_cast<uint16_t>(length);
    usbredirparser_send_interrupt_packet(g_bus.parser, r.id, &h, data, data_length);
  }
  if (r.out != nullptr) usbredirparser_free_packet_data(g_bus.parser, r.out);
  r.out = nullptr;
}

void answer_all(uint8_t status) {
  for (auto& queue : g_bus.pending) {
    for (Request& r : queue) answer(r, status);
    queue.clear();
  }
}

// Moves one packet of the oldest request on endpoint slot s; true if anything happened.
bool serve(size_t s) {
  auto& queue = g_bus.pending[s];
  if (queue.empty()) return false;
  Request& r = queue.front();
  Token t;
  bool finished = false;
  if (endpoint_is_in(r.endpoint)) {
    size_t packet = 0;
    t = in_token(s, r.in, r.length - r.in.size(), packet);
    finished = t == Token::ack && (packet < g_bus.endpoints[s].max_packet || r.in.size() == r.length);
  } else {
    const size_t n = std::min<size_t>(g_bus.endpoints[s].max_packet, r.length - r.done);
    t = out_token(s, r.out + r.done, n);
    if (t == Token::ack) r.done += static_cast<uint32_t>(n);
    finished = t == Token::ack && r.done == r.length;
  }
  if (t == Token::nak) return false;
  if (finished || t != Token::ack) {
    answer(r, status_of(t));
    queue.pop_front();
  }
  return true;
}

// Interrupt IN as a host polls it: at most one packet per endpoint per bInterval (1 ms here),
// sent unasked once the peer started receiving.
bool poll_interrupts() {
  const auto now = std::chrono::steady_clock::now();
  if (now - g_bus.last_poll < std::chrono::milliseconds(1)) return false;
  bool any = false;
  for (size_t s = 16; s < kSlots; ++s) {
    Endpoint& e = g_bus.endpoints[s];
    if (!e.receiving || !e.open || e.type != usb_redir_type_interrupt) continue;
    std::vector<uint8_t> packet;
    size_t n = 0;
    const Token t = in_token(s, packet, e.max_packet, n);
    if (t == Token::nak || (t == Token::stall && e.stall_reported)) continue;
    e.stall_reported = t == Token::stall;
    trace("interrupt in ep %02x status %u length %zu", address_of(s), status_of(t), packet.size());
    usb_redir_interrupt_packet_header h{};
    h.endpoint = address_of(s);
    h.status = status_of(t);
    h.length = static_cast<uint16_t>(packet.size());
    usbredirparser_send_interrupt_packet(g_bus.parser, g_bus.interrupt_id++, &h, packet.empty() ? nullptr : packet.data(),
                                         static_cast<int>(packet.size()));
    any = true;
  }
  if (any) g_bus.last_poll = now;
  return any;
}

void pump() {
  if (g_bus.connect_requested && g_bus.peer_hello && !g_bus.announced && !g_bus.broken) g_bus.announced = announce();
  for (bool progress = true; progress;) {
    progress = false;
    for (size_t s = 1; s < kSlots; ++s)
      if (s != kEp0In) progress = serve(s) || progress;
  }
  poll_interrupts();
}

// The parser's callbacks -----------------------------------------------------------------------

int read_peer(void*, uint8_t* data, int count) {
  const ssize_t n = ::read(g_bus.fd, data, static_cast<size_t>(count));
  if (n > 0) return static_cast<int>(n);
  if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)) return 0;
  g_bus.broken = true;  // 0: the peer hung up
  return -1;
}

int write_peer(void*, uint8_t* data, int count) {
  const ssize_t n = ::write(g_bus.fd, data, static_cast<size_t>(count));
  if (n >= 0) return static_cast<int>(n);
  if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) return 0;
  g_bus.broken = true;
  return -1;
}

void log_peer(void*, int level, const char* message) {
  if (level <= usbredirparser_warning) std::fprintf(stderr, "radbake-emulator: usbredir: %s\n", message);
}

void on_hello(void*, usb_redir_hello_header*) { g_bus.peer_hello = true; }

void on_reset(void*) {
  answer_all(usb_redir_cancelled);  // a reset aborts whatever was in flight, as on a real bus
  dcd_edpt_close_all();
  g_bus.address = 0;
  for (size_t s : {kEp0Out, kEp0In}) g_bus.endpoints[s].armed = false, g_bus.endpoints[s].stalled = false;
  DcdEvent e{};
  e.type = DcdEventType::bus_reset;
  usbd_event(e);
}

uint8_t current_configuration() {
  const ControlOutcome r = standard_request(0x80, request::get_configuration, 0, 0, 1);
  return r.data.size() == 1 ? r.data[0] : 0;
}

void send_configuration_status(uint64_t id, uint8_t status) {
  usb_redir_configuration_status_header h{};
  h.status = status;
  h.configuration = current_configuration();
  usbredirparser_send_configuration_status(g_bus.parser, id, &h);
}

// QEMU answers SET_ADDRESS itself and turns SET/GET_CONFIGURATION and SET/GET_INTERFACE into
// these packets; they go to the stack as the requests they stand for.
void on_set_configuration(void*, uint64_t id, usb_redir_set_configuration_header* h) {
  send_configuration_status(id, standard_request(0x00, request::set_configuration, h->configuration, 0, 0).status);
}

void on_get_configuration(void*, uint64_t id) { send_configuration_status(id, usb_redir_success); }

void on_set_alt_setting(void*, uint64_t id, usb_redir_set_alt_setting_header* h) {
  usb_redir_alt_setting_status_header s{};
  s.status = standard_request(0x01, request::set_interface, h->alt, h->interface, 0).status;
  s.interface = h->interface;
  s.alt = s.status == usb_redir_success ? h->alt : 0;
  usbredirparser_send_alt_setting_status(g_bus.parser, id, &s);
}

void on_get_alt_setting(void*, uint64_t id, usb_redir_get_alt_setting_header* h) {
  const ControlOutcome r = standard_request(0x81, request::get_interface, 0, h->interface, 1);
  usb_redir_alt_setting_status_header s{};
  s.status = r.data.size() == 1 ? uint8_t{usb_redir_success} : r.status;
  s.interface = h->interface;
  s.alt = r.data.size() == 1 ? r.data[0] : 0;
  usbredirparser_send_alt_setting_status(g_bus.parser, id, &s);
}

void interrupt_receiving(uint64_t id, uint8_t endpoint, bool on) {
  trace("%s interrupt receiving ep %02x", on ? "start" : "stop", endpoint);
  Endpoint& e = g_bus.endpoints[slot(endpoint)];
  usb_redir_interrupt_receiving_status_header s{};
  s.endpoint = endpoint;
  const bool valid = endpoint_is_in(endpoint) && e.open && e.type == usb_redir_type_interrupt;
  s.status = static_cast<uint8_t>(valid || !on ? usb_redir_success : usb_redir_inval);
  e.receiving = valid && on;
  e.stall_reported = false;
  usbredirparser_send_interrupt_receiving_status(g_bus.parser, id, &s);
}

void on_start_interrupt_receiving(void*, uint64_t id, usb_redir_start_interrupt_receiving_header* h) {
  interrupt_receiving(id, h->endpoint, true);
}

void on_stop_interrupt_receiving(void*, uint64_t id, usb_redir_stop_interrupt_receiving_header* h) {
  interrupt_receiving(id, h->endpoint, false);
}

void on_cancel(void*, uint64_t id) {
  for (auto& queue : g_bus.pending)
    for (auto r = queue.begin(); r != queue.end(); ++r)
      if (r->id == id) {
        answer(*r, usb_redir_cancelled);
        queue.erase(r);
        return;
      }
  // Already answered: the peer drops that answer when it arrives.
}

void on_control(void*, uint64_t id, usb_redir_control_packet_header* h, uint8_t* data, int data_length) {
  const uint8_t setup[kSetupBytes] = {h->requesttype,
                                      h->request,
                                      static_cast<uint8_t>(h->value),
                                      static_cast<uint8_t>(h->value >> 8),
                                      static_cast<uint8_t>(h->index),
                                      static_cast<uint8_t>(h->index >> 8),
                                      static_cast<uint8_t>(h->length),
                                      static_cast<uint8_t>(h->length >> 8)};
  const bool in = (h->requesttype & kDirIn) != 0;
  ControlOutcome r;
  if (!in && data_length != h->length) r.status = usb_redir_inval;
  else r = control_transfer(setup, data, in ? 0 : static_cast<size_t>(data_length));
  if (data != nullptr) usbredirparser_free_packet_data(g_bus.parser, data);
  usb_redir_control_packet_header answer_header = *h;
  answer_header.status = r.status;
  answer_header.length = in ? static_cast<uint16_t>(r.data.size()) : (r.status == usb_redir_success ? h->length : 0);
  usbredirparser_send_control_packet(g_bus.parser, id, &answer_header, r.data.empty() ? nullptr : r.data.data(),
                                     static_cast<int>(r.data.size()));
}

// A data request joins its endpoint's queue; pump() serves it as the stack arms transfers.
void queue_request(uint64_t id, uint8_t endpoint, uint8_t type, uint32_t length, uint8_t* data, int data_length) {
  trace("request id %llu ep %02x type %u length %u", static_cast<unsigned long long>(id), endpoint, type, length);
  const Endpoint& e = g_bus.endpoints[slot(endpoint)];
  Request r{id, endpoint, type, length, data, 0, {}};
  const bool in = endpoint_is_in(endpoint);
  const bool fits = in ? data_length == 0 : static_cast<uint32_t>(data_length) == length;
  if (!e.open || e.type != type || !fits || endpoint_number(endpoint) == 0) {
    answer(r, usb_redir_inval);  // not an endpoint of the configuration, or a malformed request
    return;
  }
  g_bus.pending[slot(endpoint)].push_back(std::move(r));
}

void on_bulk(void*, uint64_t id, usb_redir_bulk_packet_header* h, uint8_t* data, int data_length) {
  const bool long_lengths = usbredirparser_have_cap(g_bus.parser, usb_redir_cap_32bits_bulk_length) &&
                            usbredirparser_peer_has_cap(g_bus.parser, usb_redir_cap_32bits_bulk_length);
  const uint32_t length = h->length | (long_lengths ? uint32_t{h->length_high} << 16 : 0u);
  queue_request(id, h->endpoint, usb_redir_type_bulk, length, data, data_length);
}

void on_interrupt(void*, uint64_t id, usb_redir_interrupt_packet_header* h, uint8_t* data, int data_length) {
  // Interrupt IN is never requested packet by packet: the peer starts receiving instead.
  if (endpoint_is_in(h->endpoint)) {
    if (data != nullptr) usbredirparser_free_packet_data(g_bus.parser, data);
    Request refused{id, h->endpoint, usb_redir_type_interrupt, 0, nullptr, 0, {}};
    return answer(refused, usb_redir_inval);
  }
  queue_request(id, h->endpoint, usb_redir_type_interrupt, h->length, data, data_length);
}

}  // namespace

// The dcd.h functions ------------------------------------------------------------------------

void dcd_init() {
  if (g_bus.parser != nullptr) answer_all(usb_redir_cancelled);
  g_bus.endpoints = {};
  for (size_t s : {kEp0Out, kEp0In}) {
    g_bus.endpoints[s].open = true;
    g_bus.endpoints[s].type = usb_redir_type_control;
    g_bus.endpoints[s].max_packet = kEp0MaxPacket;
  }
  g_bus.address = 0;
  g_bus.connect_requested = false;
}

// The peer learns of the device at the next usbredir_service, once its hello is in.
void dcd_connect() { g_bus.connect_requested = true; }

// The peer addresses the device itself; the address only matters to the stack.
void dcd_set_address(uint8_t address) { g_bus.address = address; }

bool dcd_edpt_open(uint8_t address, uint8_t transfer_type, uint16_t max_packet) {
  if (endpoint_number(address) == 0) return false;
  Endpoint& e = g_bus.endpoints[slot(address)];
  const bool receiving = e.receiving;  // the peer's request to poll survives a re-open
  e = Endpoint{};
  e.open = true;
  e.type = transfer_type;
  e.max_packet = max_packet;
  e.receiving = receiving;
  return true;
}

void dcd_edpt_close_all() {
  for (size_t s = 1; s < kSlots; ++s)
    if (s != kEp0In) g_bus.endpoints[s] = Endpoint{};
}

bool dcd_edpt_xfer(uint8_t address, uint8_t* buffer, uint16_t length) {
  Endpoint& e = g_bus.endpoints[slot(address)];
  if (!e.open || e.armed || (length > 0 && buffer == nullptr)) return false;
  if (endpoint_number(address) != 0) trace("arm ep %02x length %u", address, length);
  e.armed = true;
  e.buffer = buffer;
  e.length = length;
  e.moved = 0;
  return true;
}

void dcd_edpt_stall(uint8_t address) {
  g_bus.endpoints[slot(address)].stalled = true;
  g_bus.endpoints[slot(address)].stall_reported = false;
}

void dcd_edpt_clear_stall(uint8_t address) { g_bus.endpoints[slot(address)].stalled = false; }

}  // namespace radbake::fw::usb

namespace radbake::emulator {

using namespace radbake::fw::usb;

void usbredir_attach(int fd) {
  usbredir_detach();
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
  g_bus.fd = fd;
  g_bus.broken = false;
  g_bus.peer_hello = false;
  g_bus.announced = false;
  usbredirparser* p = usbredirparser_create();
  p->log_func = log_peer;
  p->read_func = read_peer;
  p->write_func = write_peer;
  p->hello_func = on_hello;
  p->reset_func = on_reset;
  p->set_configuration_func = on_set_configuration;
  p->get_configuration_func = on_get_configuration;
  p->set_alt_setting_func = on_set_alt_setting;
  p->get_alt_setting_func = on_get_alt_setting;
  p->start_interrupt_receiving_func = on_start_interrupt_receiving;
  p->stop_interrupt_receiving_func = on_stop_interrupt_receiving;
  p->cancel_data_packet_func = on_cancel;
  p->control_packet_func = on_control;
  p->bulk_packet_func = on_bulk;
  p->interrupt_packet_func = on_interrupt;
  uint32_t caps[USB_REDIR_CAPS_SIZE] = {};
  for (int cap : {usb_redir_cap_connect_device_version, usb_redir_cap_ep_info_max_packet_size, usb_redir_cap_64bits_ids,
                  usb_redir_cap_32bits_bulk_length})
    usbredirparser_caps_set_cap(caps, cap);
  char version[] = "radbake-emulator";
  usbredirparser_init(p, version, caps, USB_REDIR_CAPS_SIZE, usbredirparser_fl_usb_host);
  g_bus.parser = p;
  usbredirparser_do_write(p);
}

bool usbredir_service() {
  if (g_bus.parser == nullptr) return false;
  if (!g_bus.broken) {
    const int read = usbredirparser_do_read(g_bus.parser);
    if (read == usbredirparser_read_parse_error) fail("the peer sent a malformed packet");
  }
  if (!g_bus.broken) pump();
  if (!g_bus.broken && usbredirparser_has_data_to_write(g_bus.parser) > 0) usbredirparser_do_write(g_bus.parser);
  return !g_bus.broken;
}

int usbredir_wait_ms() {
  for (size_t s = 16; s < kSlots; ++s) {
    const Endpoint& e = g_bus.endpoints[s];
    if (e.receiving && e.armed && !e.stalled) return 1;
  }
  return -1;
}

short usbredir_poll_events() {
  const bool unsent = g_bus.parser != nullptr && usbredirparser_has_data_to_write(g_bus.parser) > 0;
  return static_cast<short>(POLLIN | (unsent ? POLLOUT : 0));
}

void usbredir_detach() {
  if (g_bus.parser != nullptr) {
    for (auto& queue : g_bus.pending) {
      for (Request& r : queue)
        if (r.out != nullptr) usbredirparser_free_packet_data(g_bus.parser, r.out);
      queue.clear();
    }
    usbredirparser_destroy(g_bus.parser);
  }
  if (g_bus.fd >= 0) ::close(g_bus.fd);
  g_bus.parser = nullptr;
  g_bus.fd = -1;
}

}  // namespace radbake::emulator
