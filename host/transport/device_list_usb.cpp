// The libusb part of the device listing.
#include <libusb.h>

#include <algorithm>
#include <cstdio>
#include <memory>

#include "transport/device_list.h"
#include "transport/target_spec.h"
#include "transport/usb_context.h"
#include "transport/usb_errors.h"
#include "transport/usb_interface.h"
#include "transport/usb_strings.h"

namespace radbake {
namespace {

struct DeviceListDeleter {
  void operator()(libusb_device** list) const { libusb_free_device_list(list, 1); }
};

// "bus 001 address 004 port 1-2.1": bus and address as lsusb shows them, and the port path,
// which (unlike the address) stays the same when the board is replugged into the same socket.
std::string location(libusb_device* device) {
  char text[48];
  std::snprintf(text, sizeof text, "bus %03u address %03u", unsigned{libusb_get_bus_number(device)},
                unsigned{libusb_get_device_address(device)});
  std::string out = text;
  std::uint8_t ports[8];
  const int depth = libusb_get_port_numbers(device, ports, sizeof ports);
  if (depth > 0) {
    out += " port " + std::to_string(libusb_get_bus_number(device)) + "-";
    for (int i = 0; i < depth; ++i) {
      if (i > 0) out += '.';
      out += std::to_string(ports[i]);
    }
  }
  return out;
}

bool has_link_interface(libusb_device* device) {
  libusb_config_descriptor* config = nullptr;
  if (libusb_get_active_config_descriptor(device, &config) != LIBUSB_SUCCESS) return false;
  const bool found = find_vendor_bulk_interface(*config).has_value();
  libusb_free_config_descriptor(config);
  return found;
}

}  // namespace

void list_usb_devices(const DeviceListOptions& options, DeviceListing& listing) {
  const UsbContext context;
  libusb_device** raw = nullptr;
  const ssize_t count = libusb_get_device_list(context.get(), &raw);
  if (count < 0) throw usb_error(static_cast<int>(count), "usb", "list devices");
  const std::unique_ptr<libusb_device*, DeviceListDeleter> list(raw);

  for (ssize_t i = 0; i < count; ++i) {
    libusb_device* device = list.get()[i];
    libusb_device_descriptor descriptor{};
    if (libusb_get_device_descriptor(device, &descriptor) != LIBUSB_SUCCESS) continue;
    const UsbId id{descriptor.idVendor, descriptor.idProduct};
    if (std::find(options.ids.begin(), options.ids.end(), id) == options.ids.end()) continue;

    DeviceCandidate candidate;
    candidate.transport = DeviceTransport::usb;
    candidate.vid = id.vid;
    candidate.pid = id.pid;
    candidate.path = location(device);
    // Opening is harmless (no configuration change, no interface claimed) and is the only way to
    // read the strings, and to learn whether this account may use the device at all.
    libusb_device_handle* handle = nullptr;
    const int rc = libusb_open(device, &handle);
    if (rc == LIBUSB_SUCCESS) {
      candidate.serial = usb_string_descriptor(handle, descriptor.iSerialNumber);
      candidate.manufacturer = usb_string_descriptor(handle, descriptor.iManufacturer);
      candidate.product = usb_string_descriptor(handle, descriptor.iProduct);
      libusb_close(handle);
      candidate.openable = has_link_interface(device);
      if (!candidate.openable)
        candidate.problem = "no vendor interface with one bulk IN and one bulk OUT endpoint (HID-only firmware? use hid:)";
    } else if (rc == LIBUSB_ERROR_ACCESS) {
      candidate.problem = std::string(usb_permission_hint);
    } else {
      candidate.problem = std::string("cannot open: ") + libusb_error_name(rc);
    }
    candidate.target = format_target(
        UsbTarget{id, candidate.serial.empty() ? std::nullopt : std::optional<std::string>(candidate.serial)});
    listing.devices.push_back(std::move(candidate));
  }
}

}  // namespace radbake
