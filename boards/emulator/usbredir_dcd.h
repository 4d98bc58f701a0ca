// The emulator board's USB device controller: the firmware's USB stack (firmware/usb) served over
// QEMU's usb-redir protocol, so a QEMU machine (`-device usb-redir`) sees a full-speed device.
//
// This file's functions are the board's side; the controller side is dcd.h, implemented in
// usbredir_dcd.cpp. We are usb-redir's "usb host" (the side that owns the device); the peer
// (QEMU's usb-redir device, or a test's parser) is the "usb guest" and sends SETUP, bulk and
// interrupt requests on the guest kernel's behalf. Host code: it may allocate, unlike the stack.
#pragma once

namespace radbake::emulator {

// Speaks usb-redir on `fd` (a connected stream socket, made non-blocking here) from now on and
// sends our hello. The device is announced (interfaces, endpoints, device_connect) once the
// peer's hello has arrived and the stack has called dcd_connect. One connection at a time.
void usbredir_attach(int fd);

// Reads what the peer sent, answers it through the stack, moves data between the peer's pending
// requests and the transfers the stack armed, and writes out what is queued. Call it when fd is
// readable, after the session queued bytes, and when usbredir_wait_ms runs out. False once the
// peer has hung up or the stream is broken (the reason is on stderr).
bool usbredir_service();

// How long the board may sleep before usbredir_service must run again: 1 while interrupt IN
// reports wait for the next poll interval (as a host polls every bInterval ms), else -1.
int usbredir_wait_ms();

// poll() events for the connection: POLLIN, and POLLOUT while the parser holds unsent packets.
short usbredir_poll_events();

// Closes the connection and drops the parser and every pending request.
void usbredir_detach();

}  // namespace radbake::emulator
