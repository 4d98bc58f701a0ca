#!/usr/bin/env node
// The Pico image (boards/rp2040-pico, its UF2) run under rp2040js, with a USB host on its
// controller and each of its two interfaces on a TCP port, so that radbake bakes on it with
// `--target tcp:127.0.0.1:PORT`:
//
//   node tools/rp2040js/pico.mjs IMAGE.uf2 [--bulk-port N] [--hid-port N] [--unique-id HEX16]
//                                          [--no-wfi-patch] [--request-bootsel MASK]
//
// --unique-id is the flash chip's 64-bit id, which the image reads and makes its USB serial
// number (default E6614103E7452D2F). The UF2 is programmed into flash, boot stage 2 is run as the
// boot ROM runs it (boot.mjs: the package has no ROM), and the image brings up its clocks and USB
// by itself. Once it has been enumerated (usb-host.mjs) the harness says on stderr what it found
// and where it listens:
//
//   usb: 1209:0002 release 0x0010 'radbake' 'radbake rp2040-pico' serial E6614103E7452D2F, configuration 1 of 73 bytes, hid report descriptor 25 bytes
//   bulk: PORT        (the vendor interface's bulk endpoints)
//   hid: PORT         (the HID interface's reports, unframed)
//
// --request-bootsel MASK: once enumerated, send the reset interface's BOOTSEL request (wValue MASK,
// 0..127: the boot ROM interfaces to disable) as picotool does. The image calls the boot ROM's
// reset_usb_boot, which the harness's stand-in ROM (rom.mjs) reports, and the harness stops:
//
//   usb: BOOTSEL request (wValue 0xMASK) sent to interface N
//   rom: reset_usb_boot(gpio_activity_pin_mask 0x0, disable_interface_mask 0xMASK), interrupts masked
//
// That the image reboots only after the request's status stage cannot be seen here: rp2040js
// completes an IN buffer (the status stage's zero-length packet) as soon as the image arms it and
// hands it to the host 10 µs later, so the ROM is called before the host "sees" the status. The
// stack's own tests (ResetInterface.*) check that order.
//
// Both ports serve the one running chip, so a host may move between them in one session. Ports
// of 0 (the default) take any free port, so two harnesses never race for one. It runs until
// SIGTERM or SIGINT, then prints what it executed ("instructions: ...") and exits 0. It exits 1
// for a bad image or a failed enumeration, and 3 when the core takes an exception: the image
// runs with every interrupt masked, so any exception taken is a fault (or rp2040js's WFI fault,
// which --no-wfi-patch leaves in to show it).
import { readFileSync } from 'node:fs';
import { RP2040 } from 'rp2040js';

import { bridgeInterfaces } from './interfaces.mjs';
import { bootFromFlash } from './boot.mjs';
import { patchWfiWithPrimask, supplyFlashUniqueId, supplyRoscRandomBit } from './chip.mjs';
import { installRomFunctions } from './rom.mjs';
import { loadUf2 } from './uf2.mjs';
import { UsbHost } from './usb-host.mjs';

function usage(why) {
  process.stderr.write(
    `pico.mjs: ${why}\nusage: node pico.mjs IMAGE.uf2 [--bulk-port N] [--hid-port N] [--unique-id HEX16] [--no-wfi-patch] [--request-bootsel MASK]\n`,
  );
  process.exit(2);
}

function parseArgs(argv) {
  const o = { image: null, bulkPort: 0, hidPort: 0, uniqueId: 'E6614103E7452D2F', wfiPatch: true, bootsel: null };
  for (let k = 0; k < argv.length; ++k) {
    const arg = argv[k];
    const value = () => (k + 1 < argv.length ? argv[++k] : usage(`missing value after ${arg}`));
    const port = () => {
      const n = Number(value());
      if (!Number.isInteger(n) || n < 0 || n > 65535) usage(`${arg} must be a port, 0..65535`);
      return n;
    };
    if (arg === '--bulk-port') o.bulkPort = port();
    else if (arg === '--hid-port') o.hidPort = port();
    else if (arg === '--unique-id') {
      o.uniqueId = value();
      if (!/^[0-9A-Fa-f]{16}$/.test(o.uniqueId)) usage('--unique-id must be 16 hex digits (the flash id is 8 bytes)');
    } else if (arg === '--no-wfi-patch') o.wfiPatch = false;
    else if (arg === '--request-bootsel') {
      o.bootsel = Number(value());
      if (!Number.isInteger(o.bootsel) || o.bootsel < 0 || o.bootsel > 127) usage('--request-bootsel must be 0..127 (wValue\'s low 7 bits)');
    }
    else if (arg.startsWith('--')) usage(`unknown option ${arg}`);
    else if (o.image === null) o.image = arg;
    else usage(`unexpected argument ${arg}`);
  }
  if (o.image === null) usage('no image');
  return o;
}

// rp2040js's warnings (an unmodelled register touched, an unknown instruction) each once, on
// stderr; its errors end the harness, as they mean the emulation is no longer the chip.
function logger() {
  const seen = new Set();
  const say = (component, message) => {
    const line = `rp2040js: [${component}] ${message}`;
    if (seen.has(line)) return;
    seen.add(line);
    process.stderr.write(line + '\n');
  };
  return {
    debug() {},
    info() {},
    warn: say,
    error(component, message) {
      say(component, message);
      process.exit(1);
    },
  };
}

const o = parseArgs(process.argv.slice(2));
const rp2040 = new RP2040();
rp2040.logger = logger();
try {
  loadUf2(rp2040, readFileSync(o.image), o.image);
  bootFromFlash(rp2040);
} catch (e) {
  process.stderr.write(`pico.mjs: ${e.message}\n`);
  process.exit(1);
}
const core = rp2040.core;
if (o.wfiPatch) patchWfiWithPrimask(core);
supplyFlashUniqueId(rp2040, Uint8Array.from(o.uniqueId.match(/../g), (h) => parseInt(h, 16)));
supplyRoscRandomBit(rp2040);
const hex = (n, digits = 1) => n.toString(16).padStart(digits, '0');
installRomFunctions(rp2040, {
  onResetUsbBoot({ gpioActivityPinMask, disableInterfaceMask, interruptsMasked }) {
    process.stderr.write(
      `rom: reset_usb_boot(gpio_activity_pin_mask 0x${hex(gpioActivityPinMask)}, disable_interface_mask ` +
        `0x${hex(disableInterfaceMask)}), interrupts ${interruptsMasked ? 'masked' : 'NOT masked'}\n`,
    );
    stop(); // the real ROM now resets the chip into its USB boot device, which is not modelled
  },
  onUnknown(code) {
    process.stderr.write(`rom: the image looked up '${code}', which the stand-in table does not have\n`);
  },
});

const enter = core.exceptionEntry;
core.exceptionEntry = function (number) {
  const what = number >= 16 ? `IRQ ${number - 16}` : `exception ${number}`;
  process.stderr.write(`pico.mjs: the core took ${what} at pc 0x${this.PC.toString(16)}: the image takes none (PRIMASK is set)\n`);
  process.exit(3);
  enter.call(this, number);
};

// The run loop: instructions in slices of about 20 ms, the event loop (sockets) in between. A core
// asleep in WFI skips to the model's next alarm; with none due the loop stops until the host
// sends something (kick).
const kCycleNanos = 1e9 / 125e6; // clk_sys as the image sets it
const kSliceMs = 20;
const clock = rp2040.clock;
let instructions = 0;
let busyMs = 0; // time spent emulating, not waiting for the host
let idle = false;
let scheduled = false;
const started = process.hrtime.bigint();
const host = new UsbHost(rp2040, kick);
const bridges = []; // the interfaces' bridges, once enumerated

function slice() {
  scheduled = false;
  const begin = performance.now();
  const end = begin + kSliceMs;
  let asleep = false;
  for (let k = 0; !asleep; ++k) {
    if (core.waiting) {
      if (!clock.nextAlarm) asleep = true;
      else clock.tick(clock.nanosToNextAlarm);
      continue;
    }
    clock.tick(core.executeInstruction() * kCycleNanos);
    ++instructions;
    if ((k & 0x3fff) === 0 && performance.now() >= end) break;
  }
  busyMs += performance.now() - begin;
  for (const b of bridges) b.flush();
  if (asleep) idle = true; // before attach, whose first request kicks
  else schedule();
  if (host.poll()) attach();
}

function schedule() {
  if (scheduled) return;
  scheduled = true;
  setImmediate(slice);
}

function kick() {
  if (!idle) return;
  idle = false;
  schedule();
}

async function attach() {
  try {
    const found = await host.enumerate();
    const { ports, bridges: b } = await bridgeInterfaces(host, found, o, kick);
    bridges.push(...b);
    process.stderr.write(
      `usb: ${hex(found.vid, 4)}:${hex(found.pid, 4)} release 0x${hex(found.release, 4)} '${found.manufacturer}' ` +
        `'${found.product}' serial ${found.serial}, configuration ${found.configurationValue} of ` +
        `${found.configurationBytes} bytes, hid report descriptor ${found.hidReportBytes} bytes\n` +
        `bulk: ${ports.bulk}\nhid: ${ports.hid}\n`,
    );
    if (o.bootsel !== null) {
      const { number, transfer } = host.requestBootsel(found, o.bootsel);
      process.stderr.write(`usb: BOOTSEL request (wValue 0x${hex(o.bootsel)}) sent to interface ${number}\n`);
      await transfer; // a stall or no answer throws; the ROM call usually ends the harness first
    }
  } catch (e) {
    process.stderr.write(`pico.mjs: ${e.message}\n`);
    process.exit(1);
  }
}

function stop() {
  const seconds = Number(process.hrtime.bigint() - started) / 1e9;
  const busy = busyMs / 1000;
  process.stderr.write(
    `instructions: ${instructions} in ${busy.toFixed(1)} s of emulation (${(instructions / busy / 1e6).toFixed(1)} M/s), ` +
      `${seconds.toFixed(1)} s running, ${(clock.nanos / 1e9).toFixed(3)} s of chip time\n`,
  );
  process.exit(0);
}
process.on('SIGTERM', stop);
process.on('SIGINT', stop);

schedule();
