# The seam between host and firmware: fixed-point formats, the USB identity and the wire protocol
# (frames, messages, HID reports). Freestanding C++ that both sides build: the headers as an
# INTERFACE library, the protocol's code as a STATIC library compiled with the firmware's flags
# (each board's toolchain builds it again).
add_library(radbake_shared INTERFACE)
add_library(radbake::shared ALIAS radbake_shared)
target_include_directories(radbake_shared INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)

add_library(radbake_protocol STATIC protocol/crc32.cpp protocol/cobs.cpp protocol/frame.cpp protocol/messages.cpp
                                    protocol/hid_report.cpp
                                    protocol/gather.cpp)
add_library(radbake::protocol ALIAS radbake_protocol)
target_link_libraries(radbake_protocol PUBLIC radbake_shared)
radbake_warnings(radbake_protocol)
radbake_firmware_flags(radbake_protocol)
