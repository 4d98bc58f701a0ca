# `radbake flash`'s work: the RP2040 boot ROM's PICOBOOT protocol (commands, the client over a link
# seam, the flash sequence with verify), UF2 images read and checked, and the libusb side: boards
# in BOOTSEL found and opened, running radbake boards asked to reboot into it. And a model of the
# boot ROM's PICOBOOT interface, for the tests and the emulator board's boot ROM (picoboot_model.h).
find_package(PkgConfig REQUIRED)
pkg_check_modules(RADBAKE_FLASH_LIBUSB REQUIRED IMPORTED_TARGET libusb-1.0)
radbake_host_library(flash
  flash_error.cpp
  picoboot_commands.cpp
  picoboot_client.cpp
  flash_image.cpp
  uf2_image.cpp
  usb_device_scan.cpp
  usb_boards.cpp
  picoboot_usb.cpp
  picoboot_model.cpp
)
target_link_libraries(radbake_flash PUBLIC radbake_transport radbake_shared PRIVATE PkgConfig::RADBAKE_FLASH_LIBUSB)
