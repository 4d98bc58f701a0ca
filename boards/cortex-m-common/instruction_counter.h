// Counting instructions without a cycle counter: QEMU models no DWT on these cores, but SysTick
// runs on the core clock, and under -icount QEMU's virtual clock advances a fixed time per
// instruction. So SysTick ticks are proportional to instructions executed; a loop of known
// length, run once at boot, gives the ratio, whatever clock the board set.
#pragma once

#include <stdint.h>

namespace radbake::board {

// Starts SysTick free-running on the core clock (24-bit, counting down, no interrupt).
void counter_start();

uint32_t counter_now();

// Ticks from `earlier` to `later`; correct across one wrap of the 24-bit counter.
inline uint32_t counter_elapsed(uint32_t earlier, uint32_t later) { return (earlier - later) & 0x00FFFFFFu; }

// Ticks taken by `iterations` (at least 1) passes of a two-instruction loop, plus a fixed
// overhead: the difference of two calls is the ticks of exactly 2·Δiterations instructions.
uint32_t counter_loop_ticks(uint32_t iterations);

}  // namespace radbake::board
