# The Cortex-M0 image for qemu-system-arm -M microbit (see board.h).
# STACK_BYTES: the linker script's __stack_bytes, which the stack bound checks against.
file(STRINGS memory.ld _stack REGEX "^__stack_bytes = [0-9]+;")
string(REGEX REPLACE "[^0-9]" "" _stack "${_stack}")
radbake_qemu_board(radbake-qemu-microbit STACK_BYTES ${_stack} SOURCES clock.cpp uart.cpp)
