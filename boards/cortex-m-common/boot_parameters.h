// Words the host's launcher writes into RAM before the image starts (QEMU's generic loader:
// -device loader,addr=0x20000000,data=...,data-len=4): a fresh random value each boot, so each
// boot has its own session id as the protocol requires, and whether to report instruction counts.
// The linker script places them at the start of RAM and startup never clears them.
#pragma once

#include <stdint.h>

namespace radbake::board {

struct BootParameters {
  uint32_t nonce;          // non-zero and different on every launch; 0 if no launcher wrote it
  uint32_t report_counts;  // 1: print counters over semihosting (QEMU started with -semihosting)
};

inline constexpr uint32_t kBootParametersAddress = 0x20000000u;

extern BootParameters g_boot_parameters;

}  // namespace radbake::board
