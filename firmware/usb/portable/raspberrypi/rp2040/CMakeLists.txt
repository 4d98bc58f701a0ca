# The RP2040's USB controller driver (the stack's dcd.h for this chip; TinyUSB's
# portable/raspberrypi/rp2040): a library a board on the chip links beside radbake_usb.
# EXCLUDE_FROM_ALL: built only for an image that links it.
add_library(radbake_usb_dcd_rp2040 STATIC EXCLUDE_FROM_ALL dcd_rp2040.cpp)
add_library(radbake::usb_dcd_rp2040 ALIAS radbake_usb_dcd_rp2040)
target_include_directories(radbake_usb_dcd_rp2040 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(radbake_usb_dcd_rp2040 PUBLIC radbake_usb)
radbake_warnings(radbake_usb_dcd_rp2040)
radbake_firmware_flags(radbake_usb_dcd_rp2040)
