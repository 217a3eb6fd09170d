#!/usr/bin/env python3
"""The shared-clip benchmark (issue 19): `mocast eval --clips` on every shared BVH clip.

Two runs of the built mocast: every committed model on every clip beside both baselines (the
best committed row per clip), and the model mocast picks on each clip's first half, scored on
its second half. Writes bench/results/clips.json and prints the summary as Markdown. This is
accuracy, not speed: no peer runs beside it; its baselines are zero and constant velocity.
    bench/clips_report.py --mocast build/mocast --out bench/results/clips.json FOLDER...
"""
import argparse
import json
import subprocess
import sys


def run(mocast, folders, pick):
    cmd = [mocast, "eval", "--clips", *folders, "--json"] + (["--pick"] if pick else [])
    done = subprocess.run(cmd, capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"clips_report: {' '.join(cmd)} failed:\n{done.stderr}")
    return json.loads(done.stdout)


def best_rows(scored):
    rows = []
    for clip in scored["clips"]:
        models = [m for m in clip["models"] if not m["baseline"]]
        best = min(models, key=lambda m: m["mean_mm"])
        rows.append({"clip": clip["clip"], "fps": clip["fps"], "windows": clip["windows"],
                     "horizon_ms": clip["horizon_ms"], "best_model": best["model"],
                     "best_mm": best["mean_mm"], "zero_velocity_mm": best["zero_velocity_mm"],
                     "constant_velocity_mm": best["constant_velocity_mm"]})
    return rows


def summary(picked):
    n = len(picked)
    mean = lambda key: sum(p[key] for p in picked) / max(n, 1)
    better = [min(p["zero_velocity_mm"], p["constant_velocity_mm"]) for p in picked]
    return {"clips": n, "picked_mm": mean("mean_mm"), "zero_velocity_mm": mean("zero_velocity_mm"),
            "constant_velocity_mm": mean("constant_velocity_mm"),
            "better_baseline_per_clip_mm": sum(better) / max(n, 1),
            "beats_both": sum(p["beats_both"] for p in picked),
            "improvement_on_better_mean_baseline": 1 - mean("mean_mm") / min(
                mean("zero_velocity_mm"), mean("constant_velocity_mm"))}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--mocast", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("folders", nargs="+")
    a = ap.parse_args()
    scored, picked = run(a.mocast, a.folders, False), run(a.mocast, a.folders, True)["picked"]
    s = summary(picked)
    report = {"area": "clips", "command": "scripts/bench clips", "folders": a.folders,
              "summary": s, "picked": picked, "best_committed_per_clip": best_rows(scored),
              "all": scored}
    with open(a.out + ".tmp", "w") as f:
        json.dump(report, f, indent=1)
    import os
    os.replace(a.out + ".tmp", a.out)
    print(f"| clips | picked | zero-velocity | constant velocity | pick beats both |")
    print(f"|---|---|---|---|---|")
    print(f"| {s['clips']} | {s['picked_mm']:.1f} mm | {s['zero_velocity_mm']:.1f} mm | "
          f"{s['constant_velocity_mm']:.1f} mm | {s['beats_both']} of {s['clips']} |")
    print(f"improvement on the better baseline's mean: {100 * s['improvement_on_better_mean_baseline']:.1f}%")
    failing = [p for p in picked if not p["beats_both"]]
    for p in failing:
        print(f"  no better than a baseline: {p['clip']} ({p['picked']} {p['mean_mm']:.1f} mm; "
              f"zero {p['zero_velocity_mm']:.1f}, constant {p['constant_velocity_mm']:.1f})")


if __name__ == "__main__":
    sys.exit(main())
