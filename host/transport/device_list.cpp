#include "transport/device_list.h"

#include <algorithm>
#include <exception>
#include <tuple>

namespace radbake {

std::string_view transport_name(DeviceTransport transport) {
  switch (transport) {
    case DeviceTransport::usb: return "usb";
    case DeviceTransport::hid: return "hid";
    case DeviceTransport::serial: return "serial";
  }
  return "?";
}

DeviceListing list_devices(const DeviceListOptions& options) {
  DeviceListing listing;
  // Each subsystem on its own: a machine without libusb access can still list its ttys.
  const auto attempt = [&](const char* name, void (*part)(const DeviceListOptions&, DeviceListing&)) {
    try {
      part(options, listing);
    } catch (const std::bad_alloc&) {
      throw;
    } catch (const std::exception& e) {
      listing.warnings.push_back(std::string(name) + ": " + e.what());
    }
  };
  if (options.usb) attempt("usb", list_usb_devices);
  if (options.hid) attempt("hid", list_hid_devices);
  if (options.serial) attempt("serial", list_serial_ports);
  std::sort(listing.devices.begin(), listing.devices.end(),
            [](const auto& a, const auto& b) { return std::tie(a.transport, a.path) < std::tie(b.transport, b.path); });
  return listing;
}

}  // namespace radbake
