#!/usr/bin/env python3
"""The UF2 checker against a real image and against copies broken one way each: it must accept
the first and refuse every other with the reason named. Also pins the boot2 CRC to the published
CRC-32/MPEG-2 check value, so checker and image builder cannot agree on a wrong CRC.

usage: uf2_check_test.py FILE.uf2 IMAGE.bin
"""
import struct
import sys

import rp2040_boot2
import uf2
import uf2_check


def broken(data, offset, value):
    out = bytearray(data)
    struct.pack_into('<I', out, offset, value)
    return bytes(out)


def main():
    uf2_file, image_file = sys.argv[1], sys.argv[2]
    with open(uf2_file, 'rb') as f:
        data = f.read()
    with open(image_file, 'rb') as f:
        image = f.read()
    failures = []
    if rp2040_boot2.crc32_mpeg2(b'123456789') != 0x0376E6E7:
        failures.append('crc32_mpeg2 does not give the CRC-32/MPEG-2 check value')
    count, _ = uf2_check.check(data, len(image))
    if count < 2:
        failures.append(f'{count} blocks: the test needs an image of at least two')
    # The payloads, joined, must be the image itself.
    payloads = b''.join(data[k * 512 + 32:k * 512 + 32 + 256] for k in range(count))
    if payloads[:len(image)] != image or any(payloads[len(image):]):
        failures.append('the payloads are not the image followed by zero padding')
    second = uf2.BLOCK_BYTES  # block 1: its payload starts with the vector table
    cases = [  # (what is broken, the reason the checker must give)
        ('start magic', 'bad magic numbers', broken(data, second, 0x12345678)),
        ('end magic', 'bad magic numbers', broken(data, second + uf2.BLOCK_BYTES - 4, 0)),
        ('family id', 'family 0x00000000', broken(data, second + 28, 0)),
        ('payload size', 'payload of 476 bytes', broken(data, second + 16, 476)),
        ('block number', 'numbered 0 of', broken(data, second + 20, 0)),
        ('address', 'breaks the contiguous run',
         broken(data, second + 12, uf2.FLASH_BASE_RP2040 + 2 * uf2.PAYLOAD_BYTES)),
        ('boot2 code', 'boot2 CRC', broken(data, 32 + rp2040_boot2.CODE_BYTES - 4, 0xFFFFFFFF)),
        ('file length', 'not a whole number', data[:-1]),
        ('stack pointer', 'initial stack pointer', broken(data, second + 32, 0x10000000)),
        ('reset vector', 'reset handler', broken(data, second + 36, 0x10000200)),
    ]
    for what, reason, bad in cases:
        try:
            uf2_check.check(bad, len(image))
            failures.append(f'accepted a file with a broken {what}')
        except uf2_check.Bad as e:
            if reason not in str(e):
                failures.append(f'refused a broken {what} for another reason: {e}')
    try:
        uf2_check.check(data, len(image) + 4 * uf2.PAYLOAD_BYTES)
        failures.append('accepted a block count that does not match the image')
    except uf2_check.Bad:
        pass
    for f in failures:
        print('FAIL:', f)
    if failures:
        sys.exit(1)
    print(f'uf2 checker: accepts {uf2_file} ({count} blocks), refuses all {len(cases) + 1} broken copies')


if __name__ == '__main__':
    main()
