# Host-side device transports: tty, loopback TCP, USB bulk (libusb) and USB HID (hidapi), the
# --target grammar and the device listing. Users include "transport/transport.h" and friends.
find_package(PkgConfig REQUIRED)
# hidapi's hidraw backend, not its libusb one: it talks to the kernel's hidraw node, so the kernel's
# usbhid driver stays bound (no detaching, no fight with other HID users of the board), the hidraw
# udev rule alone grants access, and it reports each interface's usage page from the report
# descriptor. The two backends export the same symbols, so only one may be linked.
pkg_check_modules(RADBAKE_LIBUSB REQUIRED IMPORTED_TARGET libusb-1.0)
pkg_check_modules(RADBAKE_HIDAPI REQUIRED IMPORTED_TARGET hidapi-hidraw)

add_library(radbake_transport STATIC
  target_spec.cpp
  loopback.cpp
  posix_errors.cpp
  fd_stream.cpp
  serial_transport.cpp
  tcp_transport.cpp
  usb_context.cpp
  usb_errors.cpp
  usb_interface.cpp
  usb_strings.cpp
  usb_transport.cpp
  hid_reports.cpp
  hid_errors.cpp
  hid_library.cpp
  hid_transport.cpp
  wide_string.cpp
  device_list.cpp
  device_list_usb.cpp
  device_list_hid.cpp
  device_list_serial.cpp
  open_transport.cpp
)
add_library(radbake::transport ALIAS radbake_transport)
radbake_host_include_root(radbake_transport transport)
# Private: no public header of this library includes libusb.h or hidapi.h (only the internal
# descriptor and error-mapping headers do, and the tests link the libraries themselves).
target_link_libraries(radbake_transport PRIVATE PkgConfig::RADBAKE_LIBUSB PkgConfig::RADBAKE_HIDAPI)
# The USB identity and the HID report framing the firmware uses too (shared/).
target_link_libraries(radbake_transport PUBLIC radbake_protocol)
target_compile_features(radbake_transport PUBLIC cxx_std_20)
radbake_warnings(radbake_transport)
