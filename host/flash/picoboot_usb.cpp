#include "flash/picoboot_usb.h"

#include <libusb.h>

#include "flash/flash_error.h"
#include "flash/usb_boards.h"
#include "flash/usb_device_scan.h"
#include "transport/usb_context.h"
#include "transport/usb_errors.h"
#include "transport/usb_strings.h"

namespace radbake::flash {
namespace {

// Erasing a sector takes the flash up to 400 ms (W25Q16JV: 4 KiB erase, 400 ms maximum); a
// transfer waits for its command, so generously more.
constexpr unsigned kBulkTimeoutMs = 5000, kControlTimeoutMs = 1000;
// bmRequestType: direction, vendor type, interface recipient (libusb's enums may not be or-ed in C++20).
constexpr std::uint8_t kVendorInterfaceIn = 0xC1, kVendorInterfaceOut = 0x41;

LinkResult result_of(int rc) {
  switch (rc) {
    case LIBUSB_SUCCESS: return LinkResult::ok;
    case LIBUSB_ERROR_PIPE: return LinkResult::stalled;
    case LIBUSB_ERROR_NO_DEVICE: return LinkResult::gone;
    case LIBUSB_ERROR_TIMEOUT: return LinkResult::timeout;
    default: return LinkResult::failed;
  }
}

class UsbPicobootLink : public PicobootLink {
 public:
  // The context outlives the handle: the destructor's body closes the handle before members go.
  UsbPicobootLink(std::unique_ptr<UsbContext> context, libusb_device_handle* handle, FoundInterface interface)
      : context_(std::move(context)), handle_(handle), interface_(interface) {}
  ~UsbPicobootLink() override {
    libusb_release_interface(handle_, interface_.number);
    libusb_close(handle_);
  }
  LinkResult bulk_out(std::span<const std::uint8_t> bytes) override {
    int moved = 0;
    const int rc = libusb_bulk_transfer(handle_, interface_.endpoint_out, const_cast<std::uint8_t*>(bytes.data()),
                                        static_cast<int>(bytes.size()), &moved, kBulkTimeoutMs);
    if (rc == LIBUSB_SUCCESS && static_cast<std::size_t>(moved) != bytes.size()) return LinkResult::failed;
    return result_of(rc);
  }
  LinkResult bulk_in(std::span<std::uint8_t> into, std::size_t& received) override {
    int moved = 0;
    const int rc = libusb_bulk_transfer(handle_, interface_.endpoint_in, into.data(), static_cast<int>(into.size()), &moved,
                                        kBulkTimeoutMs);
    received = static_cast<std::size_t>(moved);
    return result_of(rc);
  }
  std::optional<std::array<std::uint8_t, picoboot::kStatusBytes>> command_status() override {
    std::array<std::uint8_t, picoboot::kStatusBytes> out{};
    const int rc = libusb_control_transfer(handle_, kVendorInterfaceIn, picoboot::kIfCmdStatus, 0, interface_.number, out.data(),
                                           out.size(), kControlTimeoutMs);
    if (rc != static_cast<int>(out.size())) return std::nullopt;
    return out;
  }
  LinkResult interface_reset() override {
    const int rc = libusb_control_transfer(handle_, kVendorInterfaceOut, picoboot::kIfReset, 0, interface_.number, nullptr, 0,
                                           kControlTimeoutMs);
    if (rc < 0) return result_of(rc);
    libusb_clear_halt(handle_, interface_.endpoint_in);
    libusb_clear_halt(handle_, interface_.endpoint_out);
    return LinkResult::ok;
  }

 private:
  std::unique_ptr<UsbContext> context_;
  libusb_device_handle* handle_;
  FoundInterface interface_;
};

// Holds the context while the device is opened, then hands it to the link.
struct Opened {
  libusb_device_handle* handle = nullptr;
  FoundInterface interface;
  int error = LIBUSB_ERROR_NOT_FOUND;
};

}  // namespace

std::unique_ptr<PicobootLink> open_picoboot(const std::string& serial) {
  auto context = std::make_unique<UsbContext>();
  Opened opened;
  scan_usb_devices(
      kBootromUsbId,
      [&](libusb_device* device, const libusb_device_descriptor& descriptor) {
        libusb_device_handle* handle = nullptr;
        const int rc = libusb_open(device, &handle);
        if (rc != LIBUSB_SUCCESS) {
          opened.error = rc;
          return false;
        }
        libusb_config_descriptor* config = nullptr;
        std::optional<FoundInterface> found;
        if (usb_string_descriptor(handle, descriptor.iSerialNumber) == serial &&
            libusb_get_active_config_descriptor(device, &config) == LIBUSB_SUCCESS) {
          found = find_interface(*config, picoboot::kInterfaceProtocol, 2);
          libusb_free_config_descriptor(config);
        }
        if (!found) {
          libusb_close(handle);
          return false;
        }
        opened = {handle, *found, LIBUSB_SUCCESS};
        return true;
      },
      context->get());
  const std::string name = "BOOTSEL board " + serial;
  if (opened.error == LIBUSB_ERROR_ACCESS)
    throw FlashError(FlashError::Kind::permission, name + ": " + std::string(usb_permission_hint));
  if (!opened.handle) throw FlashError(FlashError::Kind::no_device, name + ": not attached (or it has no PICOBOOT interface)");
  // The kernel binds nothing to a vendor interface; detach anyway where a driver is, as picotool does.
  libusb_set_auto_detach_kernel_driver(opened.handle, 1);
  if (const int rc = libusb_claim_interface(opened.handle, opened.interface.number); rc != LIBUSB_SUCCESS) {
    libusb_close(opened.handle);
    const bool denied = rc == LIBUSB_ERROR_ACCESS;
    throw FlashError(denied ? FlashError::Kind::permission : FlashError::Kind::io,
                     name + ": claim the PICOBOOT interface: " + libusb_error_name(rc) +
                         (rc == LIBUSB_ERROR_BUSY ? " (is picotool or another radbake flash running?)" : ""));
  }
  auto link = std::make_unique<UsbPicobootLink>(std::move(context), opened.handle, opened.interface);
  link->interface_reset();  // a clean start, whatever a previous client left
  return link;
}

}  // namespace radbake::flash
