// The USB host side of rp2040js's device-mode controller model (RPUSBController): a bus reset once
// the image pulls D+ up, enumeration as a host does it (device descriptor, SET_ADDRESS, device,
// configuration and string descriptors, SET_CONFIGURATION, the HID report descriptor), then the
// data endpoints as pipes the harness bridges to sockets.
//
// How the model talks (rp2040js's own USBCDC drives it the same way): sendSetupPacket() puts a
// SETUP in the DPRAM; each IN buffer the image arms comes out in onEndpointWrite(endpoint, bytes);
// each OUT buffer it arms is announced by onEndpointRead(endpoint, size) and filled by
// endpointReadDone(endpoint, bytes) (a host NAKs until it has data: the harness keeps the request
// until it does). The model reports nothing for a STALL: it only shows as bit 11 of the
// buffer-control word, which a control transfer that draws no answer reads before giving up.
const kSetupTimeoutNanos = 100e6; // 100 ms of simulated time: a device answers a request in µs
const kStatusSettleNanos = 20e3; // after the status stage, before the next request
const kSieCtrlPullupEn = 1 << 16;
const kBufStall = 1 << 11;
const kDpramBufCtrl = 0x80;

export const kDescriptor = { device: 1, configuration: 2, string: 3, interface: 4, endpoint: 5, hid: 0x21, hidReport: 0x22 };

function setup(requestType, request, value, index, length) {
  return Uint8Array.of(requestType, request, value & 0xff, value >> 8, index & 0xff, index >> 8, length & 0xff, length >> 8);
}

// EP0: one control transfer at a time, a promise for its IN data (or its status stage).
class ControlPipe {
  constructor(usb, clock, kick) {
    this.usb = usb;
    this.clock = clock;
    this.kick = kick;
    this.current = null;
    this.outArmed = false; // the image has armed EP0 OUT (for a status stage)
    this.timeout = clock.createAlarm(() => this.expire());
    this.settle = clock.createAlarm(() => this.finish());
  }

  transfer(packet) {
    if (this.current) throw new Error('usb host: a control transfer is already running');
    const length = packet[6] | (packet[7] << 8);
    return new Promise((resolve, reject) => {
      this.current = { packet, in: (packet[0] & 0x80) !== 0, length, data: [], dataDone: false, resolve, reject };
      this.outArmed = false;
      this.timeout.schedule(kSetupTimeoutNanos);
      this.usb.sendSetupPacket(packet);
      this.kick();
    });
  }

  onWrite(bytes) {
    const t = this.current;
    if (!t) return;
    if (!t.in) {
      if (bytes.length === 0) this.complete(); // the status stage of a request without data
      return;
    }
    if (t.dataDone) return;
    t.data.push(...bytes);
    if (bytes.length < 64 || t.data.length >= t.length) {
      t.dataDone = true;
      this.status();
    }
  }

  onRead() {
    this.outArmed = true;
    if (this.current?.dataDone) this.status();
  }

  // The host's zero-length OUT packet ends an IN transfer, once the image has armed for it.
  status() {
    if (!this.outArmed || this.current.statusSent) return;
    this.current.statusSent = true;
    this.outArmed = false;
    this.usb.endpointReadDone(0, new Uint8Array(0));
    this.complete();
  }

  complete() {
    this.timeout.cancel();
    this.settle.schedule(kStatusSettleNanos);
    this.kick();
  }

  finish() {
    const t = this.current;
    this.current = null;
    t.resolve(Uint8Array.from(t.data));
  }

  expire() {
    const t = this.current;
    if (!t) return;
    this.current = null;
    const view = this.usb.rp2040.usbDPRAMView;
    const stalled = (view.getUint32(kDpramBufCtrl, true) | view.getUint32(kDpramBufCtrl + 4, true)) & kBufStall;
    const what = Array.from(t.packet, (b) => b.toString(16).padStart(2, '0')).join(' ');
    t.reject(new Error(`usb host: request [${what}] ${stalled ? 'was stalled by the device' : 'drew no answer in 100 ms'}`));
  }
}

// An OUT endpoint: the image arms a buffer, the harness fills it when it has bytes.
class OutPipe {
  constructor(usb, endpoint, kick) {
    this.usb = usb;
    this.endpoint = endpoint;
    this.kick = kick;
    this.armed = null; // the size of the buffer the image armed and nobody filled yet
    this.next = null; // () => Uint8Array | null: the next packet to send, if any
  }
  onArmed(size) {
    this.armed = size;
    this.offer();
  }
  offer() {
    if (this.armed === null || !this.next) return;
    const packet = this.next(this.armed);
    if (!packet) return;
    this.armed = null;
    this.usb.endpointReadDone(this.endpoint, packet);
    this.kick();
  }
}

function parseConfiguration(bytes) {
  const interfaces = [];
  let hidReportBytes = 0;
  for (let at = 0; at + 2 <= bytes.length && bytes[at] >= 2; at += bytes[at]) {
    const type = bytes[at + 1];
    if (type === kDescriptor.interface)
      interfaces.push({ number: bytes[at + 2], klass: bytes[at + 5], subclass: bytes[at + 6], protocol: bytes[at + 7], endpoints: [] });
    else if (type === kDescriptor.endpoint && interfaces.length)
      interfaces.at(-1).endpoints.push({
        address: bytes[at + 2],
        type: bytes[at + 3] & 3,
        maxPacket: bytes[at + 4] | (bytes[at + 5] << 8),
      });
    else if (type === kDescriptor.hid) hidReportBytes = bytes[at + 7] | (bytes[at + 8] << 8);
  }
  return { interfaces, hidReportBytes };
}

function stringOf(descriptor) {
  let text = '';
  for (let k = 2; k + 1 < descriptor.length; k += 2) text += String.fromCharCode(descriptor[k] | (descriptor[k + 1] << 8));
  return text;
}

export class UsbHost {
  // kick: called after anything that can wake the core (the harness's run loop may be idle).
  constructor(rp2040, kick) {
    this.rp2040 = rp2040;
    const usb = (this.usb = rp2040.usbCtrl);
    this.kick = kick;
    this.control = new ControlPipe(usb, rp2040.clock, kick);
    this.outPipes = new Map();
    this.inSinks = new Map();
    this.armedEarly = new Map();
    this.attached = false;
    this.resetSeen = null;
    usb.onUSBEnabled = () => {}; // a controller switched on is not yet on the bus: poll() waits for D+'s pull-up
    usb.onResetReceived = () => this.resetSeen?.();
    usb.onEndpointWrite = (endpoint, bytes) => {
      if (endpoint === 0) this.control.onWrite(bytes);
      else this.inSinks.get(endpoint)?.(bytes);
    };
    usb.onEndpointRead = (endpoint, size) => {
      if (endpoint === 0) this.control.onRead(size);
      else if (this.outPipes.has(endpoint)) this.outPipes.get(endpoint).onArmed(size);
      else this.armedEarly.set(endpoint, size); // armed at SET_CONFIGURATION, before its pipe exists
    };
  }

  // Called by the run loop between slices: a device whose pull-up is on is attached, and reset.
  poll() {
    if (this.attached || !(this.usb.sieCtrl & kSieCtrlPullupEn)) return false;
    this.attached = true;
    return true;
  }

  async reset() {
    await new Promise((resolve) => {
      this.resetSeen = resolve;
      this.usb.resetDevice(); // the model raises BUS_RESET 10 ms later; the image clears it
      this.kick();
    });
    this.resetSeen = null;
  }

  request(requestType, request, value, index, length) {
    return this.control.transfer(setup(requestType, request, value, index, length));
  }
  descriptor(type, index, length, languageOrInterface = 0, recipient = 0) {
    return this.request(0x80 | recipient, 6, (type << 8) | index, languageOrInterface, length);
  }

  // Enumerates as a host does; returns what it learnt. Throws naming the request that failed.
  async enumerate() {
    await this.reset();
    const first = await this.descriptor(kDescriptor.device, 0, 64);
    if (first.length < 8 || first[1] !== kDescriptor.device) throw new Error('usb host: no device descriptor');
    await this.request(0x00, 5, 1, 0, 0); // SET_ADDRESS 1
    const device = await this.descriptor(kDescriptor.device, 0, 18);
    if (device.length !== 18) throw new Error(`usb host: device descriptor of ${device.length} bytes, not 18`);
    const vid = device[8] | (device[9] << 8), pid = device[10] | (device[11] << 8);
    const head = await this.descriptor(kDescriptor.configuration, 0, 9);
    const total = head[2] | (head[3] << 8);
    const configuration = await this.descriptor(kDescriptor.configuration, 0, total);
    if (configuration.length !== total)
      throw new Error(`usb host: configuration of ${configuration.length} bytes, wTotalLength says ${total}`);
    const languages = await this.descriptor(kDescriptor.string, 0, 255);
    const language = languages.length >= 4 ? languages[2] | (languages[3] << 8) : 0x0409;
    const strings = {};
    for (const [name, index] of [['manufacturer', device[14]], ['product', device[15]], ['serial', device[16]]])
      strings[name] = index ? stringOf(await this.descriptor(kDescriptor.string, index, 255, language)) : '';
    await this.request(0x00, 9, configuration[5], 0, 0); // SET_CONFIGURATION
    const parsed = parseConfiguration(configuration);
    const hid = parsed.interfaces.find((i) => i.klass === 0x03);
    const hidReport = hid
      ? await this.descriptor(kDescriptor.hidReport, 0, parsed.hidReportBytes, hid.number, 0x01)
      : new Uint8Array(0);
    return {
      vid,
      pid,
      release: device[12] | (device[13] << 8),
      configurationBytes: configuration.length,
      configurationValue: configuration[5],
      ...strings,
      interfaces: parsed.interfaces,
      hidReportBytes: hidReport.length,
    };
  }

  // The reset interface's BOOTSEL request (firmware/usb/reset_interface.h: class 0xFF, subclass 0,
  // protocol 1; class request 0x01 to the interface, wValue the ROM interfaces to disable), as
  // picotool sends it. Returns the interface's number and the transfer (which the device's reboot
  // may end before it resolves); throws naming the interface when there is none.
  requestBootsel(found, disableMask) {
    const reset = found.interfaces.find((i) => i.klass === 0xff && i.subclass === 0x00 && i.protocol === 0x01);
    if (!reset) throw new Error('usb host: the configuration has no reset interface (class ff/00/01)');
    return { number: reset.number, transfer: this.request(0x21, 0x01, disableMask, reset.number, 0) };
  }

  // next(size) gives the packet for an armed OUT buffer of `size` bytes, or null for none yet.
  outPipe(endpoint, next) {
    const pipe = new OutPipe(this.usb, endpoint, this.kick);
    pipe.next = next;
    this.outPipes.set(endpoint, pipe);
    if (this.armedEarly.has(endpoint)) pipe.onArmed(this.armedEarly.get(endpoint));
    return pipe;
  }
  onIn(endpoint, sink) {
    this.inSinks.set(endpoint & 0x0f, sink);
  }
}
