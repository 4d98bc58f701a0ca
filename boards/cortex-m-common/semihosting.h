// Text to the debugger's console (ARM semihosting), for counters only: the image calls it only
// when the launcher asked (boot parameters), since without a debugger or QEMU's -semihosting the
// BKPT it executes is a fault.
#pragma once

#include <stdint.h>

namespace radbake::board {

void semihosting_write(const char* text);  // SYS_WRITE0: a NUL-terminated string

// Appends "name=0x<hex>" and a space to `out` (no printf: it would bring newlib's heap in).
char* append_hex_field(char* out, const char* name, uint32_t value);

}  // namespace radbake::board
