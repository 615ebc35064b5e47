#!/usr/bin/env python3
"""Time to a given mean relative error against the committed references, per scene and
method, median of several seeds; writes a Markdown table and one SVG plot per scene.

Usage (from the repository root, after building):
  scripts/time_to_error.py [--target 0.05] [--budget 60] [--seeds 1 2 3] [--out out/tte]
"""
import argparse
import json
import os
import statistics
import subprocess

SCENES = {  # scene: (width, height)
    "glass_sphere": (128, 96),
    "mirror_room": (128, 96),
    "cornell": (128, 128),
    "single_plane": (128, 96),
    "hud": (240, 120),  # data/hud/hud.json; not in the default list (its reference is long)
}
DEFAULT_SCENES = ["glass_sphere", "mirror_room", "cornell", "single_plane"]


def scene_path(scene):
    return "data/hud/hud.json" if scene == "hud" else f"data/scenes/{scene}.json"
METHODS = ["pt", "pm", "cpim"]  # auto runs one of these, bit for bit: its row is that method's


def first_time_below(log, target):
    for p in log["phases"]:
        e = p.get("reference_error")
        if e is not None and e <= target:
            return p["time_s"], (p.get("map_bytes", 0), p.get("filter_bytes", 0)), p["phase"]
    return None, None, None


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--target", type=float, default=0.05)
    ap.add_argument("--budget", type=float, default=60)
    ap.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3])
    ap.add_argument("--out", default="out/tte")
    ap.add_argument("--bin", default="build/apps/imphoton")
    ap.add_argument("--scenes", nargs="+", default=DEFAULT_SCENES, choices=list(SCENES))
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    rows = []
    for scene in a.scenes:
        w, h = SCENES[scene]
        logs = []
        for method in METHODS:
            times, mems = [], []
            for seed in a.seeds:
                stem = f"{a.out}/{scene}_{method}_{seed}"
                subprocess.run([a.bin, "render", scene_path(scene), "--method", method, "--seed", str(seed),
                                "--width", str(w), "--height", str(h), "--time", str(a.budget),
                                "--target-error", "0", "--reference", f"data/references/{scene}_pt.exr",
                                "--reference-target", str(a.target),
                                "-o", stem + ".exr", "--log", stem + ".log.json", "--quiet"],
                               check=True, stdout=subprocess.DEVNULL)
                log = json.load(open(stem + ".log.json"))
                t, mem, _ = first_time_below(log, a.target)
                times.append(t if t is not None else float("inf"))
                mems.append(mem or (0, 0))
                if seed == a.seeds[0]:
                    logs.append(stem + ".log.json")
                    resolved = log["method"]
            med = statistics.median(times)
            # map bytes and cpim's filter layer (its records and pixel index), the median of each
            mem = tuple(statistics.median(m[k] for m in mems) for k in range(2))
            rows.append((scene, method, resolved, med, mem, times))
        subprocess.run([a.bin, "convergence", *logs, "-o", f"docs/convergence-{scene}.svg",
                        "--title", f"{scene}: mean relative error against the path-traced reference"],
                       check=True, stdout=subprocess.DEVNULL)
    for scene in a.scenes:
        w, h = SCENES[scene]
        stem = f"{a.out}/{scene}_auto"
        subprocess.run([a.bin, "render", scene_path(scene), "--phases", "1", "--width", str(w),
                        "--height", str(h), "-o", stem + ".exr", "--log", stem + ".log.json", "--quiet"],
                       check=True, stdout=subprocess.DEVNULL)
        log = json.load(open(stem + ".log.json"))
        print(f"- {scene}: auto runs `{log['method']}` ({log.get('method_reason', '')})")
    print()
    print(f"| scene | method | ran | time to {100 * a.target:g} % (median s) | runs (s) | "
          "map memory at that point | cpim filter layer |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for scene, method, resolved, med, mem, times in rows:
        fmt = lambda t: "not reached" if t == float("inf") else f"{t:.2f}"
        print(f"| {scene} | {method} | {resolved} | {fmt(med)} | {', '.join(fmt(t) for t in times)} | "
              f"{mem[0] / 1e6:.1f} MB | {mem[1] / 1e6:.1f} MB |")


if __name__ == "__main__":
    main()
