#!/usr/bin/env python3
"""Render time of two builds side by side: the same renders (scene, method, size, phases,
seed) alternately with binary A and binary B, several rounds; prints the median render time
(the convergence log's total_time_s) of each, the ratio B / A of the medians and of the
fastest runs (less sensitive to a busy machine), and checks that both
builds reached the same estimated error (identical images give identical errors).

Usage (from the repository root):
  scripts/ab_render_time.py --a OLD/imphoton --b NEW/imphoton [--rounds 5]
      [--case SCENE METHOD WIDTH HEIGHT PHASES] ...
"""
import argparse
import json
import os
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


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--a", required=True)
    ap.add_argument("--b", required=True)
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--case", nargs=5, action="append")
    args = ap.parse_args()
    cases = [(c[0], c[1], int(c[2]), int(c[3]), int(c[4])) for c in args.case] if args.case \
        else DEFAULT_CASES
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
