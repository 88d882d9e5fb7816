#!/usr/bin/env python3
"""Converts ETH/UCY pedestrian annotations into a Lookout track file.

Lookout's track file (docs/recorded-tracks.md) is CSV with the header
time,id,x,y: seconds, the person's id, metres in the scene's map frame.
This script reads either of the two common forms of the ETH/UCY data:

  obsmat   ETH's obsmat.txt: whitespace-separated rows
           frame pedestrian_id pos_x pos_z pos_y v_x v_z v_y
           (positions in metres on the ground plane x-y; z, the height, and
           the velocities are not used)
  trajnet  the trajnet / Social-GAN "biwi" txt form: frame ped_id x y,
           whitespace- or tab-separated

Frames are video frame numbers, annotated every 10th frame of 25 fps video,
so one annotation step is 0.4 s: time = frame / --frame-rate (25). The
script prints the step it found between a person's consecutive rows, so
that a copy numbered otherwise shows at once (then set --frame-rate).

Positions go into the scene's frame by p' = R(--rotate) (--scale p, with y
negated first by --flip-y) + --translate. Times start at 0 on the first row
kept, unless --keep-time.

    scripts/convert_eth_ucy.py obsmat.txt --format obsmat --translate 2,3 \\
        --rotate 90 --ids 171,172 -o scenarios/tracks/eth.csv
    scripts/convert_eth_ucy.py --self-test

Plain Python 3, standard library only. Exit code 2 on bad input (the file
and line named), 0 otherwise.
"""

import argparse
import math
import sys


class BadInput(Exception):
    pass


def parse_rows(lines, fmt, name):
    """(frame, id, x, y) for every non-blank, non-comment line."""
    columns = 8 if fmt == "obsmat" else 4
    rows = []
    for number, line in enumerate(lines, 1):
        text = line.strip()
        if not text or text.startswith("#"):
            continue
        cells = text.replace(",", " ").split()
        if len(cells) != columns:
            raise BadInput(f"{name}:{number}: expects {columns} numbers ({fmt}), got {len(cells)}")
        try:
            values = [float(c) for c in cells]
        except ValueError:
            raise BadInput(f"{name}:{number}: expects numbers, got '{text}'") from None
        if not all(math.isfinite(v) for v in values):
            raise BadInput(f"{name}:{number}: expects finite numbers, got '{text}'")
        frame, pid = values[0], values[1]
        x, y = (values[2], values[4]) if fmt == "obsmat" else (values[2], values[3])
        rows.append((frame, int(pid) if pid == int(pid) else pid, x, y))
    return rows


def transform(rows, args):
    angle = math.radians(args.rotate)
    c, s = math.cos(angle), math.sin(angle)
    tx, ty = args.translate
    out = []
    for frame, pid, x, y in rows:
        x, y = args.scale * x, args.scale * (-y if args.flip_y else y)
        out.append((frame / args.frame_rate, pid, c * x - s * y + tx, s * x + c * y + ty))
    return out


def convert(lines, args, name):
    rows = parse_rows(lines, args.format, name)
    if args.ids:
        wanted = set(args.ids)
        rows = [r for r in rows if str(r[1]) in wanted]
    if not rows:
        raise BadInput(f"{name}: no rows" + (" with the ids asked" if args.ids else ""))
    rows = sorted(transform(rows, args), key=lambda r: (r[0], str(r[1])))
    t0 = 0.0 if args.keep_time else rows[0][0]
    steps = []
    last = {}
    for t, pid, _, _ in rows:
        if pid in last:
            if t == last[pid]:
                raise BadInput(f"{name}: person {pid} has two rows at time {t:g} s")
            steps.append(t - last[pid])
        last[pid] = t
    out = ["time,id,x,y"]
    out += [f"{t - t0:.3f},{pid},{x:.3f},{y:.3f}" for t, pid, x, y in rows]
    steps.sort()
    step = steps[len(steps) // 2] if steps else float("nan")
    summary = f"{len(rows)} rows, {len(last)} people, median step {step:.3f} s between a person's rows"
    return "\n".join(out) + "\n", summary


def point(text):
    try:
        x, y = (float(v) for v in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expects X,Y, got '{text}'") from None
    return (x, y)


def options(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                epilog="See docs/recorded-tracks.md for the track format.")
    p.add_argument("input", nargs="?", help="obsmat.txt or a trajnet txt file")
    p.add_argument("-o", "--output", help="the track CSV to write (default: standard output)")
    p.add_argument("--format", choices=["obsmat", "trajnet"], default="trajnet",
                   help="obsmat: frame id x z y vx vz vy; trajnet: frame id x y (default)")
    p.add_argument("--frame-rate", type=float, default=25.0,
                   help="video frames per second: time = frame / this (default 25, so 10 frames = 0.4 s)")
    p.add_argument("--ids", type=lambda s: s.split(","), help="keep only these pedestrian ids (comma-separated)")
    p.add_argument("--rotate", type=float, default=0.0, help="degrees, counter-clockwise, after --scale")
    p.add_argument("--translate", type=point, default=(0.0, 0.0), help="X,Y in metres, added last")
    p.add_argument("--scale", type=float, default=1.0, help="multiplies the positions (default 1)")
    p.add_argument("--flip-y", action="store_true", help="negate y first (a left-handed image frame)")
    p.add_argument("--keep-time", action="store_true", help="keep frame / frame-rate, do not start at 0")
    p.add_argument("--self-test", action="store_true", help="convert a built-in sample and check the result")
    args = p.parse_args(argv)
    if not args.self_test and not args.input:
        p.error("give an input file (or --self-test)")
    if not (args.frame_rate > 0 and math.isfinite(args.frame_rate)):
        p.error("--frame-rate must be a positive number")
    return args


def self_test():
    # Two people of an obsmat file, frames 10 apart (0.4 s at 25 fps).
    sample = [
        "7.8000000e+02 1.0000000e+00 8.4566000e+00 0.0000000e+00 3.5766000e+00 0 0 0",
        "7.8000000e+02 2.0000000e+00 9.0000000e+00 0.0000000e+00 1.0000000e+00 0 0 0",
        "7.9000000e+02 1.0000000e+00 8.0000000e+00 0.0000000e+00 3.5000000e+00 0 0 0",
        "",
        "8.0000000e+02 1.0000000e+00 7.5000000e+00 0.0000000e+00 3.4000000e+00 0 0 0",
    ]
    args = options(["-", "--format", "obsmat", "--rotate", "90", "--translate", "1,2"])
    text, summary = convert(sample, args, "sample")
    lines = text.splitlines()
    assert lines[0] == "time,id,x,y", lines[0]
    # (8.4566, 3.5766) turned by 90 degrees is (-3.5766, 8.4566); plus (1, 2).
    assert lines[1] == "0.000,1,-2.577,10.457", lines[1]
    assert lines[3] == "0.400,1,-2.500,10.000", lines[3]
    assert lines[4] == "0.800,1,-2.400,9.500", lines[4]
    assert "median step 0.400 s" in summary, summary
    for bad, rule in [(["780 1 nan 0 1 0 0 0"], "finite"), (["780 1 2 3"], "expects 8 numbers")]:
        try:
            convert(bad, args, "bad")
        except BadInput as e:
            assert rule in str(e) and "bad:1" in str(e), str(e)
        else:
            raise AssertionError("accepted " + bad[0])
    print("convert_eth_ucy self-test: ok")
    return 0


def main(argv):
    args = options(argv)
    if args.self_test:
        return self_test()
    try:
        with open(args.input, encoding="utf-8", errors="replace") as f:
            text, summary = convert(f.readlines(), args, args.input)
    except OSError as e:
        print(f"error: {args.input}: cannot read: {e.strerror}", file=sys.stderr)
        return 2
    except BadInput as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    if args.output:
        with open(args.output, "w", encoding="utf-8") as f:
            f.write(text)
    else:
        sys.stdout.write(text)
    print(summary, file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
