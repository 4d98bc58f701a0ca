// Clocks (RP2040 datasheet 2.15-2.18): the boot ROM leaves clk_sys on the ring oscillator
// (about 6 MHz, imprecise); USB needs an exact 48 MHz, so both PLLs run from the crystal.
//   XOSC 12 MHz -> clk_ref
//   PLL_SYS: 12 MHz · 125 = 1500 MHz VCO, / 6 / 2 = 125 MHz -> clk_sys
//   PLL_USB: 12 MHz · 100 = 1200 MHz VCO, / 5 / 5 = 48 MHz -> clk_usb
// Each wait is bounded: a part that never reports ready leaves the board slower or without USB,
// never hung before its main loop.
#include "pico_board.h"
#include "rp2040.h"

namespace radbake::board {
namespace {

using namespace rp2040;

constexpr uint32_t kSpinLimit = 1000000;

void wait_until_set(uint32_t address, uint32_t bits) {
  for (uint32_t k = 0; k < kSpinLimit && (reg(address) & bits) != bits; ++k) {
  }
}

void unreset(uint32_t blocks) {
  reg(kResets + kAliasClear + kResetsReset) = blocks;
  wait_until_set(kResets + kResetsDone, blocks);
}

void start_pll(uint32_t pll, uint32_t reset_bit, uint32_t fbdiv, uint32_t postdiv1, uint32_t postdiv2) {
  reg(kResets + kAliasSet + kResetsReset) = reset_bit;  // from a known state, as the datasheet's sequence
  unreset(reset_bit);
  reg(pll + kPllCs) = 1;  // REFDIV 1: the VCO compares against the crystal itself
  reg(pll + kPllFbdiv) = fbdiv;
  reg(pll + kAliasClear + kPllPwr) = kPllPwrPd | kPllPwrVcoPd;
  wait_until_set(pll + kPllCs, kPllLock);
  reg(pll + kPllPrim) = (postdiv1 << kPllPostDiv1Shift) | (postdiv2 << kPllPostDiv2Shift);
  reg(pll + kAliasClear + kPllPwr) = kPllPwrPostDivPd;
}

}  // namespace

void clocks_init() {
  reg(kClocks + kClkSysResusCtrl) = 0;  // no resuscitation while clk_sys changes source

  // 1 ms start-up delay, in units of 256 crystal cycles: (12 MHz / 1000 + 128) / 256 = 47.
  reg(kXosc + kXoscStartup) = 47;
  reg(kXosc + kXoscCtrl) = kXoscRange1To15MHz | kXoscEnable;
  wait_until_set(kXosc + kXoscStatus, kXoscStable);

  // clk_sys back on clk_ref (the glitchless mux) while the PLL it will use is (re)started.
  reg(kClocks + kAliasClear + kClkSysCtrl) = kClkSysSrcAux;
  wait_until_set(kClocks + kClkSysSelected, 1u << 0);
  reg(kClocks + kClkRefCtrl) = kClkRefSrcXosc;
  wait_until_set(kClocks + kClkRefSelected, 1u << kClkRefSrcXosc);
  reg(kClocks + kClkRefDiv) = kClkDivOne;

  start_pll(kPllSys, kResetPllSys, 125, 6, 2);
  start_pll(kPllUsb, kResetPllUsb, 100, 5, 5);

  reg(kClocks + kClkSysDiv) = kClkDivOne;
  reg(kClocks + kClkSysCtrl) = kClkSysAuxPllSys;  // aux source chosen while the mux is on clk_ref
  reg(kClocks + kAliasSet + kClkSysCtrl) = kClkSysSrcAux;
  wait_until_set(kClocks + kClkSysSelected, 1u << 1);

  reg(kClocks + kClkUsbDiv) = kClkDivOne;
  reg(kClocks + kClkUsbCtrl) = kClkUsbAuxPllUsb | kClkEnable;

  reg(kResets + kAliasSet + kResetsReset) = kResetUsbCtrl;  // whatever a previous image left
  unreset(kResetUsbCtrl);
}

uint32_t random_word() {
  uint32_t word = 0;
  for (int k = 0; k < 32; ++k) word = (word << 1) | (reg(kRoscRandomBit) & 1u);
  return word;
}

}  // namespace radbake::board
