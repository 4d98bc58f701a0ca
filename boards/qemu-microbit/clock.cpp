// The nRF51's clock: start the 16 MHz crystal oscillator, which the UART's baud rate needs on
// real hardware (the internal RC oscillator drifts too much for 115200). Not waited for: QEMU
// does not model the CLOCK block's started event, and the UART runs on either source.
#include "nrf51.h"

namespace radbake::board {

void clock_init() { nrf51::reg(nrf51::kClock + nrf51::kTasksHfclkStart) = 1; }

}  // namespace radbake::board
