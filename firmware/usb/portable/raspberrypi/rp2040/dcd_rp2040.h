// What the RP2040's controller driver (dcd_rp2040.cpp: the stack's dcd.h for this chip) gives the
// board's loop besides dcd.h: its event pump, polled, and a sleep until the next event. The board
// takes the controller out of reset and gives it its 48 MHz clock (clk_usb) before usbd_init.
#pragma once

namespace radbake::fw::usb::rp2040 {

// Delivers every event the USB controller has raised to the stack (usbd_event); returns at once
// when there is none. The board's loop calls it each turn: the stack runs in one context, this one.
void dcd_poll();

// Sleeps until the USB controller raises an event (its interrupt pending, never taken: the board
// runs with interrupts masked).
void dcd_wait();

}  // namespace radbake::fw::usb::rp2040
