// The LM3S6965's system clock: the 8 MHz crystal through the PLL (400 MHz / 2), divided by 4 to
// 50 MHz, the part's maximum; then the clock gates of UART0 and of GPIO port A, whose pins PA0
// and PA1 carry it.
#include "board_link.h"
#include "lm3s6965.h"

namespace radbake::board {

void clock_init() {
  using namespace lm3s6965;
  // Bypass the PLL while it is reconfigured, select the 8 MHz crystal, power the PLL up.
  uint32_t rcc = reg(kSysCtl + kRcc);
  rcc |= kRccBypass;
  rcc &= ~kRccUseSysDiv;
  reg(kSysCtl + kRcc) = rcc;
  rcc = (rcc & ~(kRccXtalMask | kRccOscSrcMask | kRccPowerDown)) | kRccXtal8MHz;
  reg(kSysCtl + kRcc) = rcc;
  rcc = (rcc & ~kRccSysDivMask) | (3u << kRccSysDivShift) | kRccUseSysDiv;  // ÷4
  reg(kSysCtl + kRcc) = rcc;
  // Bounded: a PLL that never locks leaves the board on the crystal rather than hung.
  for (uint32_t k = 0; k < 100000 && (reg(kSysCtl + kRis) & kRisPllLocked) == 0; ++k) {
  }
  reg(kSysCtl + kRcc) = rcc & ~kRccBypass;
  reg(kSysCtl + kRcgc1) |= kRcgc1Uart0;
  reg(kSysCtl + kRcgc2) |= kRcgc2GpioA;
}

}  // namespace radbake::board
