#include "semihosting.h"

namespace radbake::board {

void semihosting_write(const char* text) {
  register uint32_t operation asm("r0") = 0x04;  // SYS_WRITE0
  register const char* argument asm("r1") = text;
  asm volatile("bkpt 0xAB" : "+r"(operation) : "r"(argument) : "memory");
}

char* append_hex_field(char* out, const char* name, uint32_t value) {
  while (*name != '\0') *out++ = *name++;
  *out++ = '=';
  *out++ = '0';
  *out++ = 'x';
  for (int shift = 28; shift >= 0; shift -= 4) *out++ = "0123456789abcdef"[(value >> shift) & 0xFu];
  *out++ = ' ';
  *out = '\0';
  return out;
}

}  // namespace radbake::board
