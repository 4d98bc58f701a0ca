# Host transports without a device: ptys, loopback sockets made by the test, fake sysfs trees and
# hand-built descriptors stand in. The tests reach the internal descriptor and error-mapping
# headers, so they link libusb and hidapi themselves.
find_package(PkgConfig REQUIRED)
pkg_check_modules(RADBAKE_LIBUSB REQUIRED IMPORTED_TARGET libusb-1.0)
pkg_check_modules(RADBAKE_HIDAPI REQUIRED IMPORTED_TARGET hidapi-hidraw)
radbake_test_binary(transport
  SOURCES target_spec_test.cpp posix_errors_test.cpp serial_transport_test.cpp tcp_transport_test.cpp
          usb_errors_test.cpp usb_interface_test.cpp hid_reports_test.cpp hid_errors_test.cpp device_list_test.cpp
  LINKS radbake_transport PkgConfig::RADBAKE_LIBUSB PkgConfig::RADBAKE_HIDAPI)
