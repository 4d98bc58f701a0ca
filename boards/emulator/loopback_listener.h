// The emulator's TCP links (--link tcp:PORT and usbredir:PORT): one peer on 127.0.0.1, never
// another host. The board is the server, so a port of 0 (any free one) cannot race: the peer is
// started after the port is said.
#pragma once

namespace radbake::emulator {

struct LoopbackListener {
  int fd = -1;
  int port = 0;  // the port it took
};

// Listens on 127.0.0.1:port (0: any free one); fd -1 when it cannot.
LoopbackListener listen_on_loopback(int port);

// Accepts one peer and closes the listener: the connection, or -1. The connection has
// TCP_NODELAY: the board writes its answers in small pieces (a usb-redir status header, then an
// interrupt packet), and Nagle's algorithm would hold each piece after the first until the peer
// ACKs it, which a peer with nothing to send does only at its delayed-ACK timer (40 ms on Linux).
// That held every HID report through QEMU's usb-redir 40-50 ms (README "The wire protocol").
int accept_peer(LoopbackListener& listener);

}  // namespace radbake::emulator
