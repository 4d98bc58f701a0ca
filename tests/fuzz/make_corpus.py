#!/usr/bin/env python3
"""Writes the seed corpora of the fuzz targets (kept in the repository; rerun after a protocol change).

frames/: real frames as the host sends them (COBS, CRC-32), a whole session and its pieces.
session/: the same session in fuzz_session's record format: u8 type, u8 seq, u16 length, payload.
Each session twice: COLUMN runs dense, and with their zeros as counts (protocol version 2).
"""
import pathlib, struct, zlib

SESSION = 0x5EED
PROTOCOL_VERSION = 2
ZERO_RUNS = 0x80  # in COLUMN's shift byte
here = pathlib.Path(__file__).parent

def cobs(data: bytes) -> bytes:
    out, block = bytearray(), bytearray()
    for b in data:
        if b == 0:
            out += bytes([len(block) + 1]) + block; block = bytearray()
        else:
            block.append(b)
            if len(block) == 254:
                out += bytes([255]) + block; block = bytearray()
    out += bytes([len(block) + 1]) + block
    return bytes(out)

def frame(kind, seq, payload, session=SESSION):
    raw = struct.pack('<BBHIH', kind, 0, seq, session, len(payload)) + payload
    return cobs(raw + struct.pack('<I', zlib.crc32(raw))) + b'\0'

def zero_runs(col):
    """COLUMN's zero-run body: records of u8 zeros, u8 literals, literals u16 (as the host encodes)."""
    out, k = bytearray(), 0
    while k < len(col):
        z = 0
        while k + z < len(col) and z < 255 and col[k + z] == 0: z += 1
        lits = []
        while k + z + len(lits) < len(col) and len(lits) < 255 and col[k + z + len(lits)] != 0: lits.append(col[k + z + len(lits)])
        out += struct.pack('<BB%dH' % len(lits), z, len(lits), *lits)
        k += z + len(lits)
    return bytes(out)

def column(i, col, encoded):
    if encoded:
        return struct.pack('<HBHH', i, 16 | ZERO_RUNS, 0, len(col)) + zero_runs(col)
    return struct.pack('<HBHH', i, 16, 0, len(col)) + struct.pack('<%dH' % len(col), *col)

def session_messages(n=3, mode=1, encoded=False):
    msgs = [(0x01, struct.pack('<H', PROTOCOL_VERSION)), (0x02, struct.pack('<HBB', n, 1, mode))]
    recs = b''.join(struct.pack('<IHI', 10 + i, 30000, 1000 if i == 0 else 0) for i in range(n))
    msgs.append((0x03, struct.pack('<HH', 0, n) + recs))
    if mode == 1:
        for i in range(n):
            col = [0 if j == i else 20000 for j in range(n)]
            msgs.append((0x04, column(i, col, encoded)))
    msgs.append((0x05, struct.pack('<IIB', 1 << 20, 50, 1 if mode == 2 else 0)))
    if mode == 2:
        col = [0] + [20000] * (n - 1)
        msgs.append((0x04, column(0, col, encoded)))
    msgs += [(0x06, b''), (0x07, struct.pack('<HH', 0, n))]
    return msgs

def write(folder, name, data):
    d = here / 'corpus' / folder
    d.mkdir(parents=True, exist_ok=True)
    (d / name).write_bytes(data)

for mode, encoded, label in ((1, False, 'resident'), (2, False, 'streaming'),
                             (1, True, 'resident-zero-runs'), (2, True, 'streaming-zero-runs')):
    msgs = session_messages(mode=mode, encoded=encoded)
    write('frames', f'{label}-session', b''.join(frame(t, s + 1, p) for s, (t, p) in enumerate(msgs)))
    write('session', f'{label}-session', b''.join(struct.pack('<BBH', t, s + 1, len(p)) + p for s, (t, p) in enumerate(msgs)))
    for s, (t, p) in enumerate(msgs):
        write('frames', f'{label}-{s:02d}-{t:02x}', frame(t, s + 1, p))
write('frames', 'garbage', bytes(range(1, 200)) + b'\0\0' + b'\x05\x11\0')
