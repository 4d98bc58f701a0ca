// A test tool for the guest harness (scripts/usb-guest-test), not part of the product: halts a
// USB device's endpoints with the standard request any host may send, SET_FEATURE(ENDPOINT_HALT),
// or reports them with GET_STATUS. Run before `radbake bake --target usb`, it makes the bake meet
// stalled bulk endpoints, which the host tool must clear itself (libusb_clear_halt in
// host/transport/usb_transport.cpp); run after, it shows that they were cleared.
//
//   radbake-endpoint-halt usb[:VID:PID[:SERIAL]] halt|status ENDPOINT...   (addresses in hex: 01 81)
//
// Prints "endpoint 0x81 halted 1" for each endpoint (its GET_STATUS, after acting). Exit status 1
// with the reason on stderr when the device cannot be opened or a request fails.
#include <libusb.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "transport/target_spec.h"
#include "transport/transport.h"
#include "transport/usb_context.h"
#include "transport/usb_errors.h"

namespace {

using radbake::usb_error;

constexpr unsigned kTimeoutMs = 1000;
// bmRequestType: standard request to an endpoint, host to device and device to host.
constexpr std::uint8_t kToEndpointOut = 0x02;
constexpr std::uint8_t kToEndpointIn = 0x82;
constexpr std::uint16_t kEndpointHalt = 0;  // the feature selector

std::uint8_t parse_endpoint(const std::string& text) {
  char* end = nullptr;
  const unsigned long address = std::strtoul(text.c_str(), &end, 16);
  if (text.empty() || *end != '\0' || address > 0xFF || (address & 0x0F) == 0)
    throw std::invalid_argument("'" + text + "' is not a data endpoint address in hex (e.g. 01, 81)");
  return static_cast<std::uint8_t>(address);
}

// The interface an endpoint belongs to in the active configuration: usbfs sends a request to an
// endpoint only for a program that has claimed its interface.
int interface_of(libusb_device_handle* handle, std::uint8_t endpoint, const std::string& name) {
  libusb_config_descriptor* config = nullptr;
  const int rc = libusb_get_active_config_descriptor(libusb_get_device(handle), &config);
  if (rc != LIBUSB_SUCCESS) throw usb_error(rc, name, "read configuration descriptor");
  int found = -1;
  for (int i = 0; i < config->bNumInterfaces && found < 0; ++i)
    for (int a = 0; a < config->interface[i].num_altsetting && found < 0; ++a) {
      const libusb_interface_descriptor& d = config->interface[i].altsetting[a];
      for (int e = 0; e < d.bNumEndpoints; ++e)
        if (d.endpoint[e].bEndpointAddress == endpoint) found = d.bInterfaceNumber;
    }
  libusb_free_config_descriptor(config);
  if (found < 0) throw std::invalid_argument(name + " has no endpoint " + std::to_string(endpoint));
  return found;
}

int run(const std::string& spec, const std::string& action, const std::vector<std::uint8_t>& endpoints) {
  const radbake::TargetSpec parsed = radbake::parse_target(spec);
  const auto* target = std::get_if<radbake::UsbTarget>(&parsed);
  if (target == nullptr) throw std::invalid_argument("'" + spec + "' is not a usb: target");
  if (action != "halt" && action != "status") throw std::invalid_argument("the action is halt or status, not " + action);
  const std::string name = radbake::format_target(*target);

  radbake::UsbContext context;
  libusb_device_handle* handle = libusb_open_device_with_vid_pid(context.get(), target->id.vid, target->id.pid);
  if (handle == nullptr)
    throw radbake::TransportError(radbake::TransportError::Kind::not_found, name + ": cannot open the device");
  std::vector<int> claimed;
  const auto release = [&] {
    for (int i : claimed) libusb_release_interface(handle, i);
    libusb_close(handle);
  };
  try {
    for (std::uint8_t endpoint : endpoints) {
      const int interface = interface_of(handle, endpoint, name);
      bool have = false;
      for (int i : claimed) have = have || i == interface;
      if (!have) {
        const int rc = libusb_claim_interface(handle, interface);
        if (rc != LIBUSB_SUCCESS) throw usb_error(rc, name, "claim interface " + std::to_string(interface));
        claimed.push_back(interface);
      }
      if (action == "halt") {
        const int rc = libusb_control_transfer(handle, kToEndpointOut, LIBUSB_REQUEST_SET_FEATURE, kEndpointHalt, endpoint,
                                               nullptr, 0, kTimeoutMs);
        if (rc < 0) throw usb_error(rc, name, "SET_FEATURE(ENDPOINT_HALT) on endpoint " + std::to_string(endpoint));
      }
      unsigned char status[2] = {};
      const int rc = libusb_control_transfer(handle, kToEndpointIn, LIBUSB_REQUEST_GET_STATUS, 0, endpoint, status, sizeof status,
                                             kTimeoutMs);
      if (rc != static_cast<int>(sizeof status))
        throw usb_error(rc < 0 ? rc : LIBUSB_ERROR_IO, name, "GET_STATUS of endpoint " + std::to_string(endpoint));
      std::printf("endpoint 0x%02x halted %d\n", endpoint, status[0] & 1);
    }
  } catch (...) {
    release();
    throw;
  }
  release();
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc < 4) throw std::invalid_argument("usage: radbake-endpoint-halt usb[:VID:PID[:SERIAL]] halt|status ENDPOINT...");
    std::vector<std::uint8_t> endpoints;
    for (int k = 3; k < argc; ++k) endpoints.push_back(parse_endpoint(argv[k]));
    return run(argv[1], argv[2], endpoints);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "radbake-endpoint-halt: %s\n", e.what());
    return 1;
  }
}
