#include "transport/usb_interface.h"

#include <libusb.h>

#include "radbake/usb_identity.h"

namespace radbake {
namespace {

static_assert(kUsbBulkInterfaceClass == LIBUSB_CLASS_VENDOR_SPEC, "the bulk link is on a vendor-specific interface");

std::optional<UsbBulkInterface> match(const libusb_interface_descriptor& setting) {
  if (setting.bInterfaceClass != kUsbBulkInterfaceClass) return std::nullopt;
  int outs = 0;
  int ins = 0;
  UsbBulkInterface found;
  found.interface_number = setting.bInterfaceNumber;
  found.alt_setting = setting.bAlternateSetting;
  for (int e = 0; e < setting.bNumEndpoints && setting.endpoint != nullptr; ++e) {
    const libusb_endpoint_descriptor& endpoint = setting.endpoint[e];
    if ((endpoint.bmAttributes & LIBUSB_TRANSFER_TYPE_MASK) != LIBUSB_TRANSFER_TYPE_BULK) continue;
    // Bits 0-10 are the size; bits 11-12 (extra transactions per microframe) mean nothing for bulk.
    const auto size = static_cast<std::uint16_t>(endpoint.wMaxPacketSize & 0x07FF);
    if ((endpoint.bEndpointAddress & LIBUSB_ENDPOINT_DIR_MASK) == LIBUSB_ENDPOINT_IN) {
      ++ins;
      found.endpoint_in = endpoint.bEndpointAddress;
      found.max_packet_in = size;
    } else {
      ++outs;
      found.endpoint_out = endpoint.bEndpointAddress;
      found.max_packet_out = size;
    }
  }
  if (ins != 1 || outs != 1) return std::nullopt;
  // A zero packet size is a broken descriptor; the zero-length-packet rule would divide by it.
  if (found.max_packet_in == 0 || found.max_packet_out == 0) return std::nullopt;
  return found;
}

}  // namespace

std::optional<UsbBulkInterface> find_vendor_bulk_interface(const libusb_config_descriptor& config) {
  for (int i = 0; i < config.bNumInterfaces && config.interface != nullptr; ++i) {
    const libusb_interface& interface = config.interface[i];
    for (int a = 0; a < interface.num_altsetting && interface.altsetting != nullptr; ++a)
      if (auto found = match(interface.altsetting[a])) return found;
  }
  return std::nullopt;
}

}  // namespace radbake
