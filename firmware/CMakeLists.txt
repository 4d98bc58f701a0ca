# Target-independent firmware: the solver core (and, later, the session). Built the same way for
# the host (emulator board, tests) and for every cross-compiled board.
add_library(radbake_solver STATIC solver/southwell.cpp solver/gather.cpp)
add_library(radbake::solver ALIAS radbake_solver)
target_include_directories(radbake_solver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(radbake_solver PUBLIC radbake_shared)
radbake_warnings(radbake_solver)
radbake_firmware_flags(radbake_solver)

# The session: frames from the host in, answers out, the solver in between.
add_library(radbake_session STATIC session/session.cpp)
add_library(radbake::session ALIAS radbake_session)
target_link_libraries(radbake_session PUBLIC radbake_solver radbake_protocol)
radbake_warnings(radbake_session)
radbake_firmware_flags(radbake_session)

# What every board's main shares around the session (board/board_loop.h: the session's identity,
# the main loop over a port the board gives): header-only, so it compiles in the board's own
# sources with the board's flags; a board links it.
add_library(radbake_board_loop INTERFACE)
add_library(radbake::board_loop ALIAS radbake_board_loop)
target_link_libraries(radbake_board_loop INTERFACE radbake_session)

# No floating point in the firmware (solver, session, protocol): on an x86 host, -mgeneral-regs-only turns any float or
# double operation into a compile error, so building this object library is the check.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|i.86")
  add_library(radbake_solver_float_check OBJECT solver/southwell.cpp solver/gather.cpp session/session.cpp
    ${PROJECT_SOURCE_DIR}/shared/protocol/crc32.cpp ${PROJECT_SOURCE_DIR}/shared/protocol/cobs.cpp
    ${PROJECT_SOURCE_DIR}/shared/protocol/frame.cpp ${PROJECT_SOURCE_DIR}/shared/protocol/messages.cpp
    ${PROJECT_SOURCE_DIR}/shared/protocol/hid_report.cpp ${PROJECT_SOURCE_DIR}/shared/protocol/gather.cpp
    usb/usbd.cpp usb/descriptors.cpp usb/vendor_class.cpp usb/hid_class.cpp)
  target_include_directories(radbake_solver_float_check PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(radbake_solver_float_check PRIVATE radbake_shared)
  # -ffreestanding: only the freestanding headers, as on a board.
  target_compile_options(radbake_solver_float_check PRIVATE -mgeneral-regs-only -ffreestanding)
  radbake_warnings(radbake_solver_float_check)
  radbake_firmware_flags(radbake_solver_float_check)
  set(RADBAKE_FLOAT_CHECK_FLAG -mgeneral-regs-only CACHE INTERNAL "")
endif()

add_subdirectory(usb)
