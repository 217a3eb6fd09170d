#!/usr/bin/env python3
# Writes a large BVH for the throughput benchmark: the HIERARCHY of a real clip, then its motion
# rows repeated until the file holds at least --bytes bytes, with the matching Frames: count.
# The output is a build artefact (scripts/bench puts it under build/bench); never commit it.
#   make_big_bvh.py SOURCE.bvh OUT.bvh [--bytes N]
import argparse
import os
import re
import sys


def split_bvh(data: bytes):
    """(header up to MOTION inclusive, Frame Time line, motion rows) of a BVH file."""
    frames = re.search(rb"^[ \t]*Frames:[^\r\n]*\r?\n", data, re.M | re.I)
    time = re.search(rb"^[ \t]*Frame Time:[^\r\n]*\r?\n", data, re.M | re.I)
    if not frames or not time or time.start() != frames.end():
        sys.exit(f"make_big_bvh: error: no 'Frames:' line followed by 'Frame Time:' in the source")
    rows = [r for r in data[time.end():].splitlines(keepends=True) if r.strip()]
    if rows and not rows[-1].endswith(b"\n"):
        rows[-1] += b"\n"
    return data[:frames.start()], data[time.start():time.end()], rows


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("source")
    ap.add_argument("out")
    ap.add_argument("--bytes", type=int, default=100_000_000, help="minimum output size")
    args = ap.parse_args()
    with open(args.source, "rb") as f:
        header, frame_time, rows = split_bvh(f.read())
    block = b"".join(rows)
    if not block:
        sys.exit("make_big_bvh: error: the source has no motion rows")
    copies = max(1, -(-(args.bytes - len(header)) // len(block)))
    tmp = args.out + ".tmp"
    with open(tmp, "wb") as f:
        f.write(header)
        f.write(b"Frames: %d\n" % (copies * len(rows)))
        f.write(frame_time)
        for _ in range(copies):
            f.write(block)
    os.replace(tmp, args.out)
    print(f"make_big_bvh: wrote {args.out}: {os.path.getsize(args.out)} bytes, "
          f"{copies * len(rows)} frames ({copies} copies of {os.path.basename(args.source)})")


if __name__ == "__main__":
    main()
