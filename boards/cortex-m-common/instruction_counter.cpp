#include "instruction_counter.h"

namespace radbake::board {
namespace {
// SysTick, the same on every Cortex-M core.
volatile uint32_t& syst_csr() { return *reinterpret_cast<volatile uint32_t*>(0xE000E010u); }
volatile uint32_t& syst_rvr() { return *reinterpret_cast<volatile uint32_t*>(0xE000E014u); }
volatile uint32_t& syst_cvr() { return *reinterpret_cast<volatile uint32_t*>(0xE000E018u); }
constexpr uint32_t kEnable = 1u << 0, kCoreClock = 1u << 2;
}  // namespace

void counter_start() {
  syst_rvr() = 0x00FFFFFFu;
  syst_cvr() = 0;
  syst_csr() = kEnable | kCoreClock;
}

uint32_t counter_now() { return syst_cvr(); }

uint32_t counter_loop_ticks(uint32_t iterations) {
  const uint32_t start = counter_now();
  // GCC writes v6-M inline assembly in divided syntax, where the 16-bit flag-setting form is sub.
#if defined(__ARM_ARCH_6M__)
#define RADBAKE_SUBTRACT_ONE "1: sub %0, #1\n"
#else
#define RADBAKE_SUBTRACT_ONE "1: subs %0, %0, #1\n"
#endif
  asm volatile(RADBAKE_SUBTRACT_ONE "   bne 1b\n" : "+l"(iterations) : : "cc");
  return counter_elapsed(start, counter_now());
}

}  // namespace radbake::board
