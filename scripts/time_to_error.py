#!/usr/bin/env python3
"""Time to a given mean relative error against the committed references, per scene and
method, median of several seeds; writes a Markdown table and one SVG plot per scene.

Usage (from the repository root, after building):
  scripts/time_to_error.py [--target 0.05] [--budget 60] [--seeds 1 2 3] [--out out/tte]
      [--scenes hud ...] [--methods pt cpim cpim-guided ...] [--no-plots]
      [--region symbol|spot|lcd|MASK.png]

--region also times the error over that region alone (render --reference-region): the runs
then go on until both the whole image and the region are below the target.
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
    "street_canyon": (160, 120),  # an open scene in sunlight; not in the default list either
    # data/hud/sun_reflex.json: the HUD turned so that the sun focuses onto its LCD; its
    # reference is cpim's (a path tracer finds the sun through three specular bounces by
    # chance only): data/references/hud_sun_reflex_cpim.exr
    "hud_sun_reflex": (240, 120),
    "hud_night": (240, 120),  # data/hud/night.json: the HUD at 22:00 in the low beams, LED 30 cd/m²
}
REFERENCES = {"hud_sun_reflex": "data/references/hud_sun_reflex_cpim.exr"}
DEFAULT_SCENES = ["glass_sphere", "mirror_room", "cornell", "single_plane"]


def scene_path(scene):
    if scene == "hud":
        return "data/hud/hud.json"
    if scene == "hud_sun_reflex":
        return "data/hud/sun_reflex.json"
    if scene == "hud_night":
        return "data/hud/night.json"
    return f"data/scenes/{scene}.json"


def reference_path(scene):
    return REFERENCES.get(scene, f"data/references/{scene}_pt.exr")
METHODS = ["pt", "pm", "cpim"]  # auto runs one of these, bit for bit: its row is that method's
# Rows beyond the methods: a method with settings of its own.
VARIANTS = {"cpim-guided": ["--method", "cpim", "--guide-light-paths", "true"]}


def method_args(method):
    return VARIANTS.get(method, ["--method", method])


def first_time_below(log, target, key="reference_error"):
    for p in log["phases"]:
        e = p.get(key)
        if e is not None and e <= target:
            return p["time_s"], (p.get("map_bytes", 0), p.get("filter_bytes", 0)), p["phase"]
    return None, None, None


def reaching_share(log, phase):
    """cpim: the share of its light paths (both streams) that hit an imphoton, over the phases
    up to `phase` that stored imphotons; None for the other methods."""
    reached = paths = 0
    for p in log["phases"]:
        if phase is not None and p["phase"] > phase:
            break
        if "light_paths_reaching_imphotons" in p and p.get("imphotons", 0) > 0:
            reached += p["light_paths_reaching_imphotons"]
            paths += p.get("light_paths", 0) + p.get("guided_light_paths", 0)
    return reached / paths if paths else None


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--target", type=float, default=0.05)
    ap.add_argument("--budget", type=float, default=60)
    ap.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3])
    ap.add_argument("--out", default="out/tte")
    ap.add_argument("--bin", default="build/apps/imphoton")
    ap.add_argument("--scenes", nargs="+", default=DEFAULT_SCENES, choices=list(SCENES))
    ap.add_argument("--methods", nargs="+", default=METHODS, choices=METHODS + list(VARIANTS))
    ap.add_argument("--no-plots", action="store_true", help="leave docs/convergence-*.svg as they are")
    ap.add_argument("--region", help="also time the error over this region (render --reference-region)")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    rows = []
    for scene in a.scenes:
        w, h = SCENES[scene]
        logs = []
        for method in a.methods:
            times, mems, shares, region_times = [], [], [], []
            for seed in a.seeds:
                stem = f"{a.out}/{scene}_{method}_{seed}"
                subprocess.run([a.bin, "render", scene_path(scene), *method_args(method), "--seed", str(seed),
                                "--width", str(w), "--height", str(h), "--time", str(a.budget),
                                "--target-error", "0", "--reference", reference_path(scene),
                                "--reference-target", str(a.target),
                                *(["--reference-region", a.region] if a.region else []),
                                "-o", stem + ".exr", "--log", stem + ".log.json", "--quiet"],
                               check=True, stdout=subprocess.DEVNULL)
                log = json.load(open(stem + ".log.json"))
                t, mem, phase = first_time_below(log, a.target)
                times.append(t if t is not None else float("inf"))
                if a.region:
                    rt = first_time_below(log, a.target, "reference_region_error")[0]
                    region_times.append(rt if rt is not None else float("inf"))
                mems.append(mem or (0, 0))
                share = reaching_share(log, phase)
                if share is not None:
                    shares.append(share)
                if seed == a.seeds[0]:
                    logs.append(stem + ".log.json")
                    resolved = log["method"]
            med = statistics.median(times)
            # map bytes and cpim's filter layer (its records and pixel index), the median of each
            mem = tuple(statistics.median(m[k] for m in mems) for k in range(2))
            reach = f"{100 * statistics.median(shares):.3g} %" if shares else "—"
            region = (statistics.median(region_times), region_times) if a.region else None
            rows.append((scene, method, resolved, med, mem, times, reach, region))
        if a.no_plots:
            continue
        subprocess.run([a.bin, "convergence", *logs, "-o", f"docs/convergence-{scene}.svg",
                        "--title", f"{scene}: mean relative error against {reference_path(scene)}"],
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
    region_head = f" {a.region}: time to {100 * a.target:g} % (median s) | runs (s) |" if a.region else ""
    print(f"| scene | method | ran | time to {100 * a.target:g} % (median s) | runs (s) |{region_head} "
          "map memory at that point | cpim filter layer | light paths reaching an imphoton |")
    print("| --- " * (8 + (2 if a.region else 0)) + "|")
    fmt = lambda t: "not reached" if t == float("inf") else f"{t:.2f}"
    for scene, method, resolved, med, mem, times, reach, region in rows:
        region_cells = f" {fmt(region[0])} | {', '.join(fmt(t) for t in region[1])} |" if region else ""
        print(f"| {scene} | {method} | {resolved} | {fmt(med)} | {', '.join(fmt(t) for t in times)} |"
              f"{region_cells} {mem[0] / 1e6:.1f} MB | {mem[1] / 1e6:.1f} MB | {reach} |")


if __name__ == "__main__":
    main()
