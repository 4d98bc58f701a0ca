#include "flash/usb_device_scan.h"

#include <libusb.h>

#include <memory>
#include <optional>

#include "flash/flash_error.h"
#include "transport/usb_context.h"

namespace radbake::flash {

std::optional<FoundInterface> find_interface(const libusb_config_descriptor& config, std::uint8_t protocol, int bulk_endpoints) {
  for (int i = 0; i < config.bNumInterfaces; ++i) {
    for (int a = 0; a < config.interface[i].num_altsetting; ++a) {
      const libusb_interface_descriptor& d = config.interface[i].altsetting[a];
      if (d.bInterfaceClass != 0xFF || d.bInterfaceSubClass != 0 || d.bInterfaceProtocol != protocol) continue;
      FoundInterface found{d.bInterfaceNumber, 0, 0};
      int bulk = 0;
      for (int e = 0; e < d.bNumEndpoints; ++e) {
        const libusb_endpoint_descriptor& ep = d.endpoint[e];
        if ((ep.bmAttributes & LIBUSB_TRANSFER_TYPE_MASK) != LIBUSB_TRANSFER_TYPE_BULK) continue;
        ++bulk;
        if (ep.bEndpointAddress & LIBUSB_ENDPOINT_IN) found.endpoint_in = ep.bEndpointAddress;
        else found.endpoint_out = ep.bEndpointAddress;
      }
      if (bulk != bulk_endpoints) continue;
      if (bulk_endpoints == 2 && (found.endpoint_in == 0 || found.endpoint_out == 0)) continue;
      return found;
    }
  }
  return std::nullopt;
}

void scan_usb_devices(UsbId id, const std::function<bool(libusb_device*, const libusb_device_descriptor&)>& visit,
                      libusb_context* context) {
  std::optional<UsbContext> own;
  if (!context) {
    try {
      own.emplace();
    } catch (const std::exception& e) {
      throw FlashError(FlashError::Kind::io, std::string("usb: ") + e.what());
    }
    context = own->get();
  }
  libusb_device** raw = nullptr;
  const ssize_t count = libusb_get_device_list(context, &raw);
  if (count < 0)
    throw FlashError(FlashError::Kind::io, std::string("usb: list devices: ") + libusb_error_name(static_cast<int>(count)));
  const auto free_list = [](libusb_device** list) { libusb_free_device_list(list, 1); };
  const std::unique_ptr<libusb_device*, decltype(free_list)> list(raw, free_list);
  for (ssize_t i = 0; i < count; ++i) {
    libusb_device_descriptor descriptor{};
    if (libusb_get_device_descriptor(list.get()[i], &descriptor) != LIBUSB_SUCCESS) continue;
    if (descriptor.idVendor != id.vid || descriptor.idProduct != id.pid) continue;
    if (visit(list.get()[i], descriptor)) return;
  }
}

}  // namespace radbake::flash
