# The emulator's usb-redir controller driver, and its boot ROM device, against a usb-redir guest
# parser in the same process.
find_package(PkgConfig REQUIRED)
pkg_check_modules(usbredirparser REQUIRED IMPORTED_TARGET libusbredirparser-0.5)
# The test speaks the host's HID report framing (radbake_transport).
radbake_test_binary(usbredir SOURCES guest.cpp usbredir_dcd_test.cpp bootrom_usbredir_test.cpp
                    LINKS radbake_emulator_usb radbake_transport PkgConfig::usbredirparser)

# The guest harness's tool that halts endpoints the way any host may, so the bake after it must
# clear the halts (not part of the product; copied into the guest's initramfs).
pkg_check_modules(libusb REQUIRED IMPORTED_TARGET libusb-1.0)
add_executable(radbake-endpoint-halt endpoint_halt_tool.cpp)
target_link_libraries(radbake-endpoint-halt PRIVATE radbake_transport PkgConfig::libusb)
radbake_warnings(radbake-endpoint-halt)

# End to end: a Linux guest under qemu-system-x86_64 enumerates the emulator's USB device over
# usb-redir; `radbake devices` inside it handshakes over usb and hid, and bakes through each match
# the direct link bit for bit; a bake with both bulk endpoints halted clears them and matches;
# `radbake flash` against the emulator's boot ROM fails naming a device that vanished mid-write,
# then writes, verifies and reboots it into the image's build id, and against an emulator with
# no boot ROM names the timeout; a
# bake over usb and one over hid, unplugged mid-bake, fail naming the device; re-plugged, a bake
# matches again (scripts/usb-guest-test; about 55-65 s under TCG on two busy cores). Only where QEMU, a kernel and busybox are installed, and not in sanitizer builds, whose
# tools would run under ASan inside the emulated CPU (the release run covers the path).
find_program(RADBAKE_QEMU_X86 qemu-system-x86_64)
file(GLOB _guest_kernels /boot/vmlinuz-*)
if(RADBAKE_QEMU_X86 AND _guest_kernels AND EXISTS /bin/busybox AND TARGET radbake AND NOT CMAKE_CXX_FLAGS MATCHES "sanitize")
  add_test(NAME usb_guest_enumerates_lists_and_bakes_over_usb_and_hid
    COMMAND ${PROJECT_SOURCE_DIR}/scripts/usb-guest-test ${CMAKE_BINARY_DIR})
  set_tests_properties(usb_guest_enumerates_lists_and_bakes_over_usb_and_hid PROPERTIES TIMEOUT 170 RUN_SERIAL TRUE)
elseif(TARGET radbake AND NOT CMAKE_CXX_FLAGS MATCHES "sanitize")
  radbake_test_tool_missing("qemu-system-x86_64, a kernel in /boot or /bin/busybox (Debian: qemu-system-x86 linux-image-amd64 busybox-static), for the USB guest test")
endif()
