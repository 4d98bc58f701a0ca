// One USB interface of the emulated Pico as a TCP port on loopback, speaking what radbake's
// `--target tcp:HOST:PORT` speaks: the protocol's byte stream, nothing around it. The vendor
// interface's bulk packets carry the stream as it is; the HID interface's 64-byte reports carry it
// framed as shared/include/radbake/protocol/hid_report.h says (byte 0 the count of stream bytes,
// 1..63), so the bridge frames what the host sends into reports and unframes what the image
// sends, as the host's hidapi transport would.
//
// One host at a time, as a claimed USB interface: a second connection is refused while one is
// open. Bytes the host sent that the image has not yet taken are dropped when it hangs up.
import net from 'node:net';

const kPacketBytes = 64;
const kHidPayloadMax = kPacketBytes - 1;
const kPauseBytes = 64 * 1024; // stop reading a host that is this far ahead of the image

export class Bridge {
  constructor(name, hid) {
    this.name = name;
    this.hid = hid;
    this.pending = [];
    this.pendingBytes = 0;
    this.socket = null;
    this.outgoing = []; // IN bytes not yet written to the socket
    this.pipe = null;
    this.stats = { toDevice: 0, fromDevice: 0, malformedReports: 0, connections: 0 };
  }

  // The next OUT packet for a buffer of `size` bytes, or null while the host has sent nothing.
  next(size) {
    if (this.pendingBytes === 0) return null;
    const room = this.hid ? kHidPayloadMax : Math.min(size, kPacketBytes);
    const bytes = this.take(room);
    if (this.socket?.isPaused() && this.pendingBytes < kPauseBytes / 2) this.socket.resume();
    if (!this.hid) return bytes;
    const report = new Uint8Array(kPacketBytes);
    report[0] = bytes.length;
    report.set(bytes, 1);
    return report;
  }

  take(count) {
    const out = new Uint8Array(Math.min(count, this.pendingBytes));
    let filled = 0;
    while (filled < out.length) {
      const head = this.pending[0];
      const n = Math.min(head.length, out.length - filled);
      out.set(head.subarray(0, n), filled);
      filled += n;
      if (n === head.length) this.pending.shift();
      else this.pending[0] = head.subarray(n);
    }
    this.pendingBytes -= out.length;
    this.stats.toDevice += out.length;
    return out;
  }

  // What the image sent on the IN endpoint.
  fromDevice(packet) {
    let bytes = packet;
    if (this.hid) {
      if (packet.length === 0 || packet[0] === 0) return; // padding
      if (packet[0] > kHidPayloadMax || packet[0] > packet.length - 1) {
        ++this.stats.malformedReports;
        return;
      }
      bytes = packet.subarray(1, 1 + packet[0]);
    }
    this.stats.fromDevice += bytes.length;
    if (this.socket) this.outgoing.push(Buffer.from(bytes));
  }

  // Sends what the image sent since the last flush: one write a slice of emulation, not one a packet.
  flush() {
    if (this.outgoing.length === 0) return;
    if (this.socket && !this.socket.destroyed) this.socket.write(Buffer.concat(this.outgoing));
    this.outgoing = [];
  }

  // Listens on 127.0.0.1:port (0: any free port); resolves with the port.
  listen(port, onChange) {
    const server = net.createServer((socket) => {
      if (this.socket) {
        socket.destroy();
        return;
      }
      ++this.stats.connections;
      this.socket = socket;
      socket.setNoDelay(true);
      socket.on('data', (chunk) => {
        this.pending.push(new Uint8Array(chunk.buffer, chunk.byteOffset, chunk.length));
        this.pendingBytes += chunk.length;
        if (this.pendingBytes > kPauseBytes) socket.pause();
        this.pipe?.offer();
        onChange();
      });
      socket.on('error', () => {});
      socket.on('close', () => {
        if (this.socket !== socket) return;
        this.socket = null;
        this.outgoing = [];
        this.pending = [];
        this.pendingBytes = 0;
      });
    });
    return new Promise((resolve, reject) => {
      server.once('error', reject);
      server.listen(port, '127.0.0.1', () => resolve(server.address().port));
    });
  }
}
