// The RP2040 registers this board uses (RP2040 datasheet, chapter 2 for the system blocks; the USB
// controller's are its driver's, firmware/usb/portable/raspberrypi/rp2040/rp2040_usb.h), as block
// bases and offsets. Every APB/AHB block also has atomic aliases: +0x2000 sets the written bits,
// +0x3000 clears them (datasheet 2.1.2), so a read-modify-write is never needed.
#pragma once

#include <stdint.h>

namespace radbake::board::rp2040 {

inline volatile uint32_t& reg(uint32_t address) { return *reinterpret_cast<volatile uint32_t*>(address); }
inline constexpr uint32_t kAliasSet = 0x2000, kAliasClear = 0x3000;

// Resets (2.14): a block is held in reset until its bit is cleared and RESET_DONE shows it.
inline constexpr uint32_t kResets = 0x4000C000u;
inline constexpr uint32_t kResetsReset = 0x0, kResetsDone = 0x8;
inline constexpr uint32_t kResetPllSys = 1u << 12, kResetPllUsb = 1u << 13, kResetUsbCtrl = 1u << 24;

// Crystal oscillator (2.16): the Pico's 12 MHz crystal.
inline constexpr uint32_t kXosc = 0x40024000u;
inline constexpr uint32_t kXoscCtrl = 0x00, kXoscStatus = 0x04, kXoscStartup = 0x0C;
inline constexpr uint32_t kXoscRange1To15MHz = 0xAA0, kXoscEnable = 0xFABu << 12, kXoscStable = 1u << 31;

// Ring oscillator (2.17): still running after the switch to the crystal; its random bit is the
// only entropy the chip has.
inline constexpr uint32_t kRoscRandomBit = 0x40060000u + 0x1C;

// PLLs (2.18): VCO = 12 MHz / REFDIV · FBDIV, output = VCO / POSTDIV1 / POSTDIV2.
inline constexpr uint32_t kPllSys = 0x40028000u, kPllUsb = 0x4002C000u;
inline constexpr uint32_t kPllCs = 0x0, kPllPwr = 0x4, kPllFbdiv = 0x8, kPllPrim = 0xC;
inline constexpr uint32_t kPllLock = 1u << 31;
inline constexpr uint32_t kPllPwrPd = 1u << 0, kPllPwrPostDivPd = 1u << 3, kPllPwrVcoPd = 1u << 5;
inline constexpr uint32_t kPllPostDiv1Shift = 16, kPllPostDiv2Shift = 12;

// Clock generators (2.15): CTRL, DIV (integer part from bit 8), SELECTED (one-hot of the
// glitchless source) for each clock.
inline constexpr uint32_t kClocks = 0x40008000u;
inline constexpr uint32_t kClkRefCtrl = 0x30, kClkRefDiv = 0x34, kClkRefSelected = 0x38;
inline constexpr uint32_t kClkSysCtrl = 0x3C, kClkSysDiv = 0x40, kClkSysSelected = 0x44;
inline constexpr uint32_t kClkUsbCtrl = 0x54, kClkUsbDiv = 0x58;
inline constexpr uint32_t kClkSysResusCtrl = 0x78;
inline constexpr uint32_t kClkRefSrcXosc = 2, kClkSysSrcAux = 1, kClkSysAuxPllSys = 0 << 5, kClkUsbAuxPllUsb = 0 << 5;
inline constexpr uint32_t kClkEnable = 1u << 11, kClkDivOne = 1u << 8;

// The flash interface (2.6.3, 4.10): the SSI that boot2 set up for execute-in-place, and the
// chip-select pad of the QSPI bank, which can be driven by hand.
inline constexpr uint32_t kXipSsi = 0x18000000u;
inline constexpr uint32_t kSsiCtrlr0 = 0x00, kSsiSsienr = 0x08, kSsiSer = 0x10, kSsiRxflr = 0x24, kSsiDr0 = 0x60;
inline constexpr uint32_t kSsiCtrlr0Dfs8 = 7u << 16;  // 8-bit frames, TMOD 0: transmit and receive
inline constexpr uint32_t kQspiSsCtrl = 0x40018000u + 0x0C;
inline constexpr uint32_t kOutOverShift = 8, kOutOverNormal = 0, kOutOverLow = 2, kOutOverHigh = 3;

}  // namespace radbake::board::rp2040
