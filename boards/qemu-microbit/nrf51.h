// The nRF51 registers this board uses (nRF51 Series Reference Manual: CLOCK, UART), as offsets
// from their blocks.
#pragma once

#include <stdint.h>

namespace radbake::board::nrf51 {

inline volatile uint32_t& reg(uint32_t address) { return *reinterpret_cast<volatile uint32_t*>(address); }

inline constexpr uint32_t kClock = 0x40000000u;
inline constexpr uint32_t kTasksHfclkStart = 0x000;

inline constexpr uint32_t kUart0 = 0x40002000u;
inline constexpr uint32_t kTasksStartRx = 0x000, kTasksStartTx = 0x008, kEventsRxdRdy = 0x108, kEventsTxdRdy = 0x11C,
                          kEnable = 0x500, kPselTxd = 0x50C, kPselRxd = 0x514, kRxd = 0x518, kTxd = 0x51C, kBaudrate = 0x524;
inline constexpr uint32_t kEnableUart = 4;
inline constexpr uint32_t kBaud115200 = 0x01D7E000u;
inline constexpr uint32_t kMicrobitTxPin = 24, kMicrobitRxPin = 25;  // the USB interface chip's UART

}  // namespace radbake::board::nrf51
