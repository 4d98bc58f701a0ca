// The LM3S6965 registers this board uses (Stellaris LM3S6965 data sheet: system control,
// GPIO, UART), as offsets from their blocks.
#pragma once

#include <stdint.h>

namespace radbake::board::lm3s6965 {

inline volatile uint32_t& reg(uint32_t address) { return *reinterpret_cast<volatile uint32_t*>(address); }

inline constexpr uint32_t kSysCtl = 0x400FE000u;
inline constexpr uint32_t kRis = 0x050, kRcc = 0x060, kRcgc1 = 0x104, kRcgc2 = 0x108;
inline constexpr uint32_t kRisPllLocked = 1u << 6;
inline constexpr uint32_t kRccBypass = 1u << 11, kRccPowerDown = 1u << 13, kRccUseSysDiv = 1u << 22;
inline constexpr uint32_t kRccXtalMask = 0xFu << 6, kRccXtal8MHz = 0xEu << 6, kRccOscSrcMask = 0x3u << 4;
inline constexpr uint32_t kRccSysDivShift = 23, kRccSysDivMask = 0xFu << 23;
inline constexpr uint32_t kRcgc1Uart0 = 1u << 0, kRcgc2GpioA = 1u << 0;

inline constexpr uint32_t kGpioA = 0x40004000u;
inline constexpr uint32_t kGpioAfsel = 0x420, kGpioDen = 0x51C;

inline constexpr uint32_t kUart0 = 0x4000C000u;  // a PL011
inline constexpr uint32_t kUartDr = 0x000, kUartFr = 0x018, kUartIbrd = 0x024, kUartFbrd = 0x028, kUartLcrh = 0x02C,
                          kUartCr = 0x030, kUartImsc = 0x038;
inline constexpr uint32_t kFrRxEmpty = 1u << 4, kFrTxFull = 1u << 5;
inline constexpr uint32_t kLcrhFifos = 1u << 4, kLcrh8Bits = 3u << 5;
inline constexpr uint32_t kCrEnable = 1u << 0, kCrTx = 1u << 8, kCrRx = 1u << 9;
inline constexpr uint32_t kImscRx = 1u << 4;
inline constexpr uint32_t kUart0Irq = 5;

inline constexpr uint32_t kNvicIser0 = 0xE000E100u, kNvicIcpr0 = 0xE000E280u;

}  // namespace radbake::board::lm3s6965
