# The emulator board: the same firmware as a host executable, the default target in tests and CI.
# Its USB device (the firmware's stack, firmware/usb) reaches QEMU machines over usb-redir through
# Debian's libusbredirparser; radbake_emulator_usb is that controller driver and the session's
# glue to the stack, a library so tests/usbredir drives the same code.
find_package(PkgConfig REQUIRED)
pkg_check_modules(usbredirparser REQUIRED IMPORTED_TARGET libusbredirparser-0.5)

# bootrom_usbredir is the board's boot ROM (--bootrom model): host/flash's PICOBOOT model served
# over usb-redir as a device of its own.
add_library(radbake_emulator_usb STATIC usbredir_dcd.cpp usb_link.cpp bootrom_usbredir.cpp)
target_include_directories(radbake_emulator_usb PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(radbake_emulator_usb PUBLIC radbake_usb radbake_session radbake_board_loop radbake_flash
                      PRIVATE PkgConfig::usbredirparser)
radbake_warnings(radbake_emulator_usb)

add_executable(radbake-emulator main.cpp)
target_link_libraries(radbake-emulator PRIVATE radbake_emulator_usb radbake_board_loop util)
target_include_directories(radbake-emulator PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
include(RadbakeBuildId)
radbake_build_id(radbake-emulator)
radbake_warnings(radbake-emulator)
