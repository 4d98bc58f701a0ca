# The USB device stack: descriptors, standard requests, the vendor (bulk) and HID class drivers.
# Hardware-independent; a board links it with its controller driver (dcd.h), tests with a fake.
add_library(radbake_usb STATIC usbd.cpp descriptors.cpp vendor_class.cpp hid_class.cpp reset_class.cpp)
add_library(radbake::usb ALIAS radbake_usb)
target_include_directories(radbake_usb PUBLIC ${PROJECT_SOURCE_DIR}/firmware)
target_link_libraries(radbake_usb PUBLIC radbake_protocol)
radbake_warnings(radbake_usb)
radbake_firmware_flags(radbake_usb)

# Controller drivers, one folder per chip (portable/<vendor>/<chip>, as TinyUSB's). The emulator's
# usb-redir driver is host code and stays with its board (boards/emulator).
if(CMAKE_CROSSCOMPILING AND CMAKE_SYSTEM_PROCESSOR STREQUAL "arm")
  add_subdirectory(portable/raspberrypi/rp2040)
endif()
