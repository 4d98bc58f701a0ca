#include "flash/usb_boards.h"

#include <libusb.h>

#include <cstdio>
#include <memory>

#include "flash/flash_error.h"
#include "flash/picoboot_commands.h"
#include "transport/usb_context.h"
#include "flash/usb_device_scan.h"
#include "transport/usb_errors.h"
#include "transport/usb_strings.h"

namespace radbake::flash {
namespace {

std::vector<UsbBoard> list(UsbId id, bool (*has_interface)(const libusb_config_descriptor&), const char* missing) {
  std::vector<UsbBoard> boards;
  scan_usb_devices(id, [&](libusb_device* device, const libusb_device_descriptor& descriptor) {
    UsbBoard board;
    char path[40];
    std::snprintf(path, sizeof path, "bus %03u address %03u", unsigned{libusb_get_bus_number(device)},
                  unsigned{libusb_get_device_address(device)});
    board.path = path;
    libusb_device_handle* handle = nullptr;
    const int rc = libusb_open(device, &handle);
    if (rc == LIBUSB_SUCCESS) {
      board.serial = usb_string_descriptor(handle, descriptor.iSerialNumber);
      libusb_close(handle);
      libusb_config_descriptor* config = nullptr;
      board.openable = libusb_get_active_config_descriptor(device, &config) == LIBUSB_SUCCESS && has_interface(*config);
      if (config) libusb_free_config_descriptor(config);
      if (!board.openable) board.problem = missing;
    } else if (rc == LIBUSB_ERROR_ACCESS) {
      board.problem = std::string(usb_permission_hint);
    } else {
      board.problem = std::string("cannot open: ") + libusb_error_name(rc);
    }
    boards.push_back(std::move(board));
    return false;
  });
  return boards;
}

std::string join_serials(const std::vector<UsbBoard>& boards) {
  std::string out;
  for (const UsbBoard& b : boards) out += (out.empty() ? "" : ", ") + (b.serial.empty() ? std::string("(none)") : b.serial);
  return out;
}

}  // namespace

std::vector<UsbBoard> list_bootsel_boards() {
  return list(
      kBootromUsbId,
      [](const libusb_config_descriptor& c) { return find_interface(c, picoboot::kInterfaceProtocol, 2).has_value(); },
      "no PICOBOOT interface (the boot ROM was told to disable it)");
}

std::vector<UsbBoard> list_resettable_boards() {
  return list(
      radbake_usb_id, [](const libusb_config_descriptor& c) { return find_interface(c, kResetInterfaceProtocol, 0).has_value(); },
      "no reset interface (firmware older than radbake flash: put the board in BOOTSEL by hand)");
}

UsbBoard choose_board(const std::vector<UsbBoard>& boards, const std::optional<std::string>& serial, const std::string& what) {
  std::vector<UsbBoard> matches;
  for (const UsbBoard& b : boards)
    if (!serial || b.serial == *serial) matches.push_back(b);
  if (matches.empty()) {
    if (serial && !boards.empty())
      throw FlashError(FlashError::Kind::no_device,
                       "no " + what + " has serial '" + *serial + "' (attached: " + join_serials(boards) + ")");
    throw FlashError(FlashError::Kind::no_device, "no " + what + " attached");
  }
  if (matches.size() > 1)
    throw FlashError(FlashError::Kind::several_devices, std::to_string(matches.size()) + " " + what + "s are attached (serials " +
                                                            join_serials(matches) + "); choose one with --serial");
  const UsbBoard& b = matches.front();
  if (!b.openable) {
    const bool denied = b.problem == usb_permission_hint;
    throw FlashError(denied ? FlashError::Kind::permission : FlashError::Kind::io, what + " " + b.path + ": " + b.problem);
  }
  return b;
}

void request_bootsel(const std::string& serial) {
  const UsbContext context;
  int error = LIBUSB_ERROR_NOT_FOUND;
  bool asked = false;
  scan_usb_devices(
      radbake_usb_id,
      [&](libusb_device* device, const libusb_device_descriptor& descriptor) {
        libusb_device_handle* handle = nullptr;
        if (const int rc = libusb_open(device, &handle); rc != LIBUSB_SUCCESS) {
          error = rc;
          return false;
        }
        libusb_config_descriptor* config = nullptr;
        std::optional<FoundInterface> found;
        if (usb_string_descriptor(handle, descriptor.iSerialNumber) == serial &&
            libusb_get_active_config_descriptor(device, &config) == LIBUSB_SUCCESS) {
          found = find_interface(*config, kResetInterfaceProtocol, 0);
          libusb_free_config_descriptor(config);
        }
        if (found) {
          // A class request to the interface, no data; wValue 0 keeps both of the ROM's interfaces.
          error = libusb_control_transfer(handle, 0x21 /* OUT, class, interface */, kResetRequestBootsel, 0, found->number,
                                          nullptr, 0, 1000);
          // A board that reboots before the status stage (pico-sdk's does) shows as a pipe or I/O
          // error, or as gone: the wait for the boot ROM is the real test.
          asked = error >= 0 || error == LIBUSB_ERROR_PIPE || error == LIBUSB_ERROR_IO || error == LIBUSB_ERROR_NO_DEVICE;
        }
        libusb_close(handle);
        return found.has_value();
      },
      context.get());
  if (asked) return;
  const std::string name = "radbake board " + serial;
  if (error == LIBUSB_ERROR_ACCESS)
    throw FlashError(FlashError::Kind::permission, name + ": " + std::string(usb_permission_hint));
  if (error == LIBUSB_ERROR_NOT_FOUND)
    throw FlashError(FlashError::Kind::no_device, name + ": not attached, or it has no reset interface");
  throw FlashError(FlashError::Kind::io, name + ": the reboot request failed: " + libusb_error_name(error));
}

}  // namespace radbake::flash
