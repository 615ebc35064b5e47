#!/usr/bin/env python3
"""Do pm and cpim keep converging? Renders each scene for --time seconds against its committed
reference and fits the log-log slope of the error against wall time over the last decade of
the run (from time/10 to time). The error is the log's reference_relmse_excess: the relMSE
against the reference less the reference's own noise (from its Y.stderr), so a consistent
method's curve keeps falling (slope near -1 for noise, shallower where kernel bias, shrinking
with the radii, dominates) instead of levelling off at the reference's noise. A plateau shows
as a slope near 0. Prints a Markdown table.

Usage (from the repository root, after building):
  scripts/convergence_slope.py [--time 40] [--scenes ...] [--methods pm cpim] [--out out/slope]
"""
import argparse
import json
import math
import os
import subprocess

from time_to_error import SCENES, DEFAULT_SCENES, scene_path


def fit_slope(points):
    """Least-squares slope of log y against log x."""
    xs = [math.log(x) for x, _ in points]
    ys = [math.log(y) for _, y in points]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    sxx = sum((x - mx) ** 2 for x in xs)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx if sxx > 0 else float("nan")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--time", type=float, default=40)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--scenes", nargs="+", default=DEFAULT_SCENES, choices=list(SCENES))
    ap.add_argument("--methods", nargs="+", default=["pm", "cpim"])
    ap.add_argument("--out", default="out/slope")
    ap.add_argument("--bin", default="build/apps/imphoton")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    print(f"| scene | method | phases | relMSE excess at {a.time / 10:g} s | at {a.time:g} s | "
          f"slope over the last decade | mean rel. error at {a.time:g} s |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for scene in a.scenes:
        w, h = SCENES[scene]
        for method in a.methods:
            stem = f"{a.out}/{scene}_{method}"
            subprocess.run([a.bin, "render", scene_path(scene), "--method", method,
                            "--seed", str(a.seed), "--width", str(w), "--height", str(h),
                            "--time", str(a.time), "--target-error", "0",
                            "--reference", f"data/references/{scene}_pt.exr",
                            "-o", stem + ".exr", "--log", stem + ".log.json", "--quiet"],
                           check=True, stdout=subprocess.DEVNULL)
            phases = json.load(open(stem + ".log.json"))["phases"]
            last = [(p["time_s"], p["reference_relmse_excess"]) for p in phases
                    if p["time_s"] >= a.time / 10 and (p.get("reference_relmse_excess") or 0) > 0]
            first = last[0][1] if last else float("nan")
            end = last[-1][1] if last else float("nan")
            slope = fit_slope(last) if len(last) >= 3 else float("nan")
            print(f"| {scene} | {method} | {len(phases)} | {first:.2e} | {end:.2e} | {slope:.2f} | "
                  f"{100 * phases[-1]['reference_error']:.2f} % |")


if __name__ == "__main__":
    main()
