#!/usr/bin/env python3
"""Render time of two builds side by side: the same renders (scene, method, size, phases,
seed) alternately with binary A and binary B, several rounds; prints the median render time
(the convergence log's total_time_s) of each, the ratio B / A of the medians and of the
fastest runs (less sensitive to a busy machine), and checks that both
builds reached the same estimated error (identical images give identical errors).

With --instructions it counts instead the instructions of one single-threaded render of
each (valgrind --tool=callgrind, scene build included): deterministic, for changes smaller
than a busy machine's spread.

Usage (from the repository root):
  scripts/ab_render_time.py --a OLD/imphoton --b NEW/imphoton [--rounds 5] [--instructions]
      [--case SCENE METHOD WIDTH HEIGHT PHASES] ...
"""
import argparse
import json
import os
import re
import statistics
import subprocess
import tempfile

DEFAULT_CASES = [
    ("data/scenes/cornell.json", "pt", 128, 128, 64),
    ("data/scenes/cornell.json", "pm", 128, 128, 64),
    ("data/scenes/cornell.json", "cpim", 128, 128, 64),
    ("data/scenes/glass_sphere.json", "pt", 128, 96, 64),
    ("data/scenes/glass_sphere.json", "cpim", 128, 96, 64),
    ("data/hud/hud.json", "pt", 240, 120, 16),
    ("data/hud/hud.json", "pm", 240, 120, 16),
    ("data/hud/hud.json", "cpim", 240, 120, 16),
]


def render(binary, case, seed, out):
    scene, method, w, h, phases = case
    exr = os.path.join(out, "r.exr")
    subprocess.run([binary, "render", scene, "--method", method, "--width", str(w),
                    "--height", str(h), "--phases", str(phases), "--seed", str(seed),
                    "-o", exr, "-q", "--checkpoint", "0"],
                   check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    log = json.load(open(os.path.join(out, "r.log.json")))
    return log["total_time_s"], log["phases"][-1]["estimated_error"]


def instructions(binary, case, seed, out):
    scene, method, w, h, phases = case
    res = subprocess.run(["valgrind", "--tool=callgrind",
                          "--callgrind-out-file=" + os.path.join(out, "cg.out"), binary,
                          "render", scene, "--method", method, "--width", str(w), "--height",
                          str(h), "--phases", str(phases), "--seed", str(seed), "--threads", "1",
                          "-o", os.path.join(out, "r.exr"), "-q", "--checkpoint", "0"],
                         check=True, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    return int(re.search(r"Collected : (\d+)", res.stderr).group(1))


def count_instructions(args, cases):
    print("| scene | method | size, phases | A (instructions) | B | B / A |")
    print("| --- | --- | --- | --- | --- | --- |")
    with tempfile.TemporaryDirectory() as out:
        for case in cases:
            a = instructions(args.a, case, args.seed, out)
            b = instructions(args.b, case, args.seed, out)
            print(f"| {os.path.basename(case[0])} | {case[1]} | {case[2]}x{case[3]}, {case[4]} "
                  f"| {a:_} | {b:_} | {b / a:.4f} |".replace("_", " "), flush=True)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--a", required=True)
    ap.add_argument("--b", required=True)
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--case", nargs=5, action="append")
    ap.add_argument("--instructions", action="store_true")
    args = ap.parse_args()
    if args.case:
        cases = [(c[0], c[1], int(c[2]), int(c[3]), int(c[4])) for c in args.case]
    elif args.instructions:  # smaller: valgrind runs them some 50x slower
        cases = [(c[0], c[1], c[2] // 2, c[3] // 2, max(4, c[4] // 8)) for c in DEFAULT_CASES]
    else:
        cases = DEFAULT_CASES
    if args.instructions:
        count_instructions(args, cases)
        return
    print("| scene | method | size, phases | A (s) | B (s) | B / A | fastest B / A | same error |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    with tempfile.TemporaryDirectory() as out:
        for case in cases:
            ta, tb, ea, eb = [], [], set(), set()
            for _ in range(args.rounds):
                t, e = render(args.a, case, args.seed, out)
                ta.append(t)
                ea.add(e)
                t, e = render(args.b, case, args.seed, out)
                tb.append(t)
                eb.add(e)
            ma, mb = statistics.median(ta), statistics.median(tb)
            print(f"| {os.path.basename(case[0])} | {case[1]} | {case[2]}x{case[3]}, {case[4]} "
                  f"| {ma:.3f} | {mb:.3f} | {mb / ma:.3f} | {min(tb) / min(ta):.3f} "
                  f"| {'yes' if ea == eb else 'no'} |",
                  flush=True)


if __name__ == "__main__":
    main()
