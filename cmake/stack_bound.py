#!/usr/bin/env python3
"""The worst-case stack of a firmware image, summed along its call graph, against a limit.

Compiled code: GCC's -fcallgraph-info=su files (.ci, one per object), which give each function's
frame (-fstack-usage) and its calls, indirect ones included. Library code the image links (newlib's
memcpy, libgcc's division and 64-bit helpers) has no .ci: its frames and calls are read from the
image's disassembly (push, sub sp and bl/b.w to another function). Refused, each with a message
naming the functions: a cycle (recursion cannot be bounded), a dynamic frame (alloca or a
variable-length array), an indirect call with no --indirect targets, and a worst case above --limit. A fault taken at the deepest point stacks 8 more words, counted too.

usage: stack_bound.py --elf IMAGE --objdump OBJDUMP --ci-root DIR --limit BYTES --entry NAME...
                      [--indirect NAME...] [--out stack.json]
"""
import argparse
import json
import os
import re
import subprocess
import sys

EXCEPTION_FRAME = 32  # r0-r3, r12, lr, pc, xpsr pushed by the core on a fault

NODE = re.compile(r'^node: \{ title: "([^"]+)" label: "([^"]*)"')
EDGE = re.compile(r'^edge: \{ sourcename: "([^"]+)" targetname: "([^"]+)"')
FRAME = re.compile(r'\\n(\d+) bytes \(([a-z,]+)\)')


class Failure(Exception):
    pass


def read_call_graph(root):
    """Frames and callees of every function in the .ci files under root, keyed by symbol name."""
    frames, calls, qualifiers, origin = {}, {}, {}, {}
    for directory, _, files in os.walk(root):
        for name in files:
            if not name.endswith('.ci'):
                continue
            path = os.path.join(directory, name)
            with open(path, encoding='utf-8', errors='replace') as f:
                for line in f:
                    node = NODE.match(line)
                    if node:
                        frame = FRAME.search(node.group(2))
                        if frame:
                            symbol = symbol_of(node.group(1))
                            # Weak copies of one inline function in several objects: the largest.
                            frames[symbol] = max(frames.get(symbol, 0), int(frame.group(1)))
                            qualifiers[symbol] = frame.group(2)
                            origin[symbol] = path
                        continue
                    edge = EDGE.match(line)
                    if edge:
                        calls.setdefault(symbol_of(edge.group(1)), set()).add(symbol_of(edge.group(2)))
    return frames, calls, qualifiers, origin


def symbol_of(title):
    # Local functions are titled "file:symbol"; a symbol never contains ':' or '/'.
    return title.rsplit(':', 1)[-1] if '/' in title else title


FUNCTION = re.compile(r'^[0-9a-f]+ <([^>]+)>:$')
PUSH = re.compile(r'\s(push|stmdb\s+sp!,)\s*\{([^}]*)\}')
SUB_SP = re.compile(r'\ssub(?:\.w)?\s+sp,\s*(?:sp,\s*)?#(\d+)')
DYNAMIC_SP = re.compile(r'\s(?:sub|add)(?:\.w)?\s+sp,\s*(?:sp,\s*)?r\d|\smov\s+sp,\s*r(?!7\b)')
CALL = re.compile(r'\s(bl|blx|b|b\.w|b\.n)\s+[0-9a-f]+ <([^>+]+)>')


def read_disassembly(objdump, elf):
    """Frames and callees of every function in the image, from its disassembly."""
    text = subprocess.run([objdump, '-d', '--no-show-raw-insn', elf], check=True, capture_output=True,
                          text=True).stdout
    frames, calls, dynamic = {}, {}, set()
    current = None
    for line in text.splitlines():
        start = FUNCTION.match(line)
        if start:
            current = start.group(1)
            frames[current], calls[current] = 0, set()
            continue
        if current is None:
            continue
        push = PUSH.search(line)
        if push:
            frames[current] += 4 * registers(push.group(2))
        sub = SUB_SP.search(line)
        if sub:
            frames[current] += int(sub.group(1))
        if DYNAMIC_SP.search(line):
            dynamic.add(current)
        call = CALL.search(line)
        if call and call.group(2) != current:
            calls[current].add(call.group(2))
    # Aliases (libgcc's __aeabi_idiv is __divsi3): objdump labels an address with one name.
    table = subprocess.run([objdump, '-t', elf], check=True, capture_output=True, text=True).stdout
    by_address, named = {}, {}
    for line in table.splitlines():
        fields = line.split()
        if len(fields) >= 6 and 'F' in fields[1:-3] and fields[-3] == '.text':
            named.setdefault(fields[0], []).append(fields[-1])
    for line in text.splitlines():
        start = re.match(r'^0*([0-9a-f]+) <([^>]+)>:$', line)
        if start:
            by_address[start.group(1).rjust(8, '0')] = start.group(2)
    for address, names in named.items():
        canonical = by_address.get(address)
        for name in names:
            if canonical and name not in frames:
                frames[name], calls[name] = frames[canonical], calls[canonical]
                if canonical in dynamic:
                    dynamic.add(name)
    return frames, calls, dynamic


def registers(names):
    count = 0
    for part in names.split(','):
        part = part.strip()
        if '-' in part:
            low, high = (int(r.strip()[1:]) for r in part.split('-'))
            count += high - low + 1
        elif part:
            count += 1
    return count


def worst_path(entries, frame_of, callees_of):
    memo = {}

    def visit(function, stack):
        if function in stack:
            cycle = stack[stack.index(function):] + [function]
            raise Failure('recursion, so no bound: ' + ' -> '.join(cycle))
        if function in memo:
            return memo[function]
        stack.append(function)
        best = (0, [])
        for callee in sorted(callees_of(function)):
            depth, path = visit(callee, stack)
            if depth > best[0]:
                best = (depth, path)
        stack.pop()
        memo[function] = (frame_of(function) + best[0], [function] + best[1])
        return memo[function]

    return max((visit(entry, []) for entry in entries), key=lambda r: r[0])


def main():
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('--elf', required=True)
    parser.add_argument('--objdump', required=True)
    parser.add_argument('--ci-root', required=True)
    parser.add_argument('--limit', type=int, required=True)
    parser.add_argument('--entry', nargs='+', required=True)
    parser.add_argument('--indirect', nargs='*', default=[])
    parser.add_argument('--out')
    args = parser.parse_args()
    image = os.path.basename(args.elf)
    try:
        frames, calls, qualifiers, origin = read_call_graph(args.ci_root)
        asm_frames, asm_calls, asm_dynamic = read_disassembly(args.objdump, args.elf)

        def frame_of(function):
            if function in frames:
                if 'dynamic' in qualifiers[function] and 'bounded' not in qualifiers[function]:
                    raise Failure(f'{function} has a dynamic stack frame ({origin[function]})')
                return frames[function]
            if function in asm_dynamic:
                raise Failure(f'{function} (library code) moves the stack pointer by a register amount')
            if function in asm_frames:
                return asm_frames[function]
            raise Failure(f'{function} is called but is neither compiled with -fcallgraph-info nor in the image')

        def callees_of(function):
            if function in frames:
                targets = calls.get(function, set())
                if '__indirect_call' in targets:
                    if not args.indirect:
                        raise Failure(f'{function} makes an indirect call and no --indirect targets were given')
                    targets = (targets - {'__indirect_call'}) | set(args.indirect)
                # GCC lists libgcc calls it may emit (division on v6-M) that it then did not: a
                # static link with no undefined symbols holds every function really called, so
                # a callee that is in neither the image nor the .ci files is never called.
                return {t for t in targets if t in frames or t in asm_frames}
            return asm_calls.get(function, set())

        depth, path = worst_path(args.entry, frame_of, callees_of)
    except Failure as failure:
        sys.exit(f'{image}: stack bound: {failure}')
    worst = depth + EXCEPTION_FRAME
    lines = [f'  {frame_of(f):5d}  {f}' for f in path]
    report = f'{image}: worst-case stack {worst} of {args.limit} bytes ({depth} along the path below + ' \
             f'{EXCEPTION_FRAME} for a fault taken there):\n' + '\n'.join(lines)
    if args.out:
        with open(args.out + '.tmp', 'w', encoding='utf-8') as f:
            json.dump({'image': image, 'worst_bytes': worst, 'limit_bytes': args.limit,
                       'path': [{'function': f, 'frame_bytes': frame_of(f)} for f in path]}, f, indent=1)
        os.replace(args.out + '.tmp', args.out)
    if worst > args.limit:
        sys.exit(report + f'\n{image}: stack bound: {worst} bytes exceed the board\'s stack of {args.limit}')
    print(report)


if __name__ == '__main__':
    main()
