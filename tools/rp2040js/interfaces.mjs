// The enumerated configuration's two interfaces, each bridged to its TCP port (bridge.mjs): the
// vendor interface (class 0xFF, a bulk OUT and a bulk IN endpoint) and the HID interface (class 3,
// an interrupt OUT and an interrupt IN endpoint), found by class as the host's libusb and hidapi
// transports find them, not by assumed endpoint numbers. Returns the ports and the bridges (whose
// flush() the run loop calls after each slice).
import { Bridge } from './bridge.mjs';

const kBulk = 2, kInterrupt = 3;

function endpoints(found, klass, type, what) {
  const i = found.interfaces.find((x) => x.klass === klass);
  const out = i?.endpoints.find((e) => e.type === type && !(e.address & 0x80));
  const into = i?.endpoints.find((e) => e.type === type && e.address & 0x80);
  if (!out || !into) throw new Error(`usb host: the configuration has no ${what}`);
  return { out: out.address, in: into.address & 0x0f };
}

export async function bridgeInterfaces(host, found, options, kick) {
  const ports = {}, bridges = [];
  for (const [name, klass, type, hid, port] of [
    ['bulk', 0xff, kBulk, false, options.bulkPort],
    ['hid', 0x03, kInterrupt, true, options.hidPort],
  ]) {
    const e = endpoints(found, klass, type, `${name} interface with an OUT and an IN endpoint`);
    const bridge = new Bridge(name, hid);
    bridge.pipe = host.outPipe(e.out, (size) => bridge.next(size));
    host.onIn(e.in, (packet) => bridge.fromDevice(packet));
    ports[name] = await bridge.listen(port, kick);
    bridges.push(bridge);
  }
  return { ports, bridges };
}
