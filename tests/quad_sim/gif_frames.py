#!/usr/bin/env python3
"""Prints the frame count of a GIF and its frames' distinct delays (1/100 s), read from the
file's block structure (GIF89a: header, screen descriptor, colour table, then extension and
image blocks up to the trailer), not from what the program that wrote it says.
    gif_frames.py FILE  ->  "frames N delays D1[,D2...]"  (exit 1 when the file is no GIF)"""
import sys


def sub_blocks(data, i):
    while data[i] != 0:
        i += data[i] + 1
    return i + 1


def frames(data):
    if data[:6] not in (b"GIF87a", b"GIF89a"):
        raise ValueError("no GIF header")
    flags = data[10]
    i = 13 + ((3 << ((flags & 7) + 1)) if flags & 0x80 else 0)
    count, delays = 0, set()
    while True:
        block = data[i]
        if block == 0x3B:  # trailer
            return count, delays
        if block == 0x21:  # extension: a graphic control extension holds the frame's delay
            if data[i + 1] == 0xF9:
                delays.add(data[i + 4] | data[i + 5] << 8)
            i = sub_blocks(data, i + 2)
        elif block == 0x2C:  # image descriptor, optional local colour table, LZW code size, data
            count += 1
            local = data[i + 9]
            i += 10 + ((3 << ((local & 7) + 1)) if local & 0x80 else 0)
            i = sub_blocks(data, i + 1)
        else:
            raise ValueError(f"unknown block 0x{block:02x} at byte {i}")


if __name__ == "__main__":
    try:
        n, d = frames(open(sys.argv[1], "rb").read())
    except (OSError, ValueError, IndexError) as error:
        print(f"{sys.argv[1]}: {error}", file=sys.stderr)
        sys.exit(1)
    print(f"frames {n} delays {','.join(str(x) for x in sorted(d))}")
