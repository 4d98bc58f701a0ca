#include "transport/usb_errors.h"

#include <libusb.h>

#include <string>

namespace radbake {

TransportError::Kind usb_error_kind(int libusb_error) {
  using Kind = TransportError::Kind;
  switch (libusb_error) {
    case LIBUSB_ERROR_NO_DEVICE: return Kind::gone;
    case LIBUSB_ERROR_ACCESS: return Kind::permission;
    case LIBUSB_ERROR_NOT_FOUND: return Kind::not_found;
    default: return Kind::io;
  }
}

TransportError usb_error(int libusb_error, std::string_view target, std::string_view operation) {
  // libusb_error_name and libusb_strerror know every code and say "**UNKNOWN**" for others.
  std::string message = std::string(target) + ": " + std::string(operation) + ": " + libusb_error_name(libusb_error) + " (" +
                        libusb_strerror(libusb_error) + ")";
  switch (libusb_error) {
    case LIBUSB_ERROR_ACCESS: message += "; " + std::string(usb_permission_hint); break;
    case LIBUSB_ERROR_BUSY: message += "; another program or kernel driver has claimed the interface"; break;
    case LIBUSB_ERROR_NO_DEVICE: message += "; the board was unplugged or reset"; break;
    default: break;
  }
  return TransportError(usb_error_kind(libusb_error), message);
}

}  // namespace radbake
