// Reset and the vector table of every Cortex-M image: copy .data from flash, zero .bss, run the
// static constructors, then the board's main loop. No interrupt is enabled (the link is polled), so the table
// holds the core's exceptions (a board whose chip has an interrupt controller adds its slots behind
// them: section .vectors.irq); a fault stops in a loop a debugger can find.
#include <stdint.h>

#include "boot_parameters.h"

extern "C" {
extern uint32_t __stack_top, __data_start, __data_end, __data_load, __bss_start, __bss_end;
extern void (*__init_array_start[])(), (*__init_array_end[])();
[[noreturn]] void radbake_board_main();  // main.cpp (not main: C++ forbids calling that)
[[noreturn]] void radbake_reset();
[[noreturn]] void radbake_fault();
}

namespace radbake::board {
__attribute__((section(".boot_parameters"), used)) BootParameters g_boot_parameters;
}

extern "C" void radbake_reset() {
  // Word copies through volatile pointers, so the compiler cannot turn them into memcpy/memset
  // calls that would run before the memory they use is set up.
  const volatile uint32_t* from = &__data_load;
  for (volatile uint32_t* to = &__data_start; to < &__data_end;) *to++ = *from++;
  for (volatile uint32_t* to = &__bss_start; to < &__bss_end;) *to++ = 0;
  for (auto* ctor = __init_array_start; ctor < __init_array_end; ++ctor) (*ctor)();
  radbake_board_main();
}

extern "C" void radbake_fault() {
  for (;;) {
  }
}

namespace {
using Handler = void (*)();
// Initial stack pointer, then reset, NMI, HardFault, MemManage, BusFault, UsageFault (the last
// three reserved on v6-M), four reserved, SVCall, DebugMon, reserved, PendSV, SysTick.
__attribute__((section(".vectors"), used)) const Handler kVectors[16] = {reinterpret_cast<Handler>(&__stack_top),
                                                                         radbake_reset,
                                                                         radbake_fault,
                                                                         radbake_fault,
                                                                         radbake_fault,
                                                                         radbake_fault,
                                                                         radbake_fault,
                                                                         nullptr,
                                                                         nullptr,
                                                                         nullptr,
                                                                         nullptr,
                                                                         radbake_fault,
                                                                         radbake_fault,
                                                                         nullptr,
                                                                         radbake_fault,
                                                                         radbake_fault};
}  // namespace
