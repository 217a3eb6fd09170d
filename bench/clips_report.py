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
import os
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
        models = [m for m in clip["models"] if not m["baseline"] and m["mean_mm"] is not None]
        if not models:
            continue
        best = min(models, key=lambda m: m["mean_mm"])
        rows.append({"clip": clip["clip"], "fps": clip["fps"], "windows": clip["windows"],
                     "horizon_ms": clip["horizon_ms"], "best_model": best["model"],
                     "best_mm": best["mean_mm"], "zero_velocity_mm": best["zero_velocity_mm"],
                     "constant_velocity_mm": best["constant_velocity_mm"]})
    return rows


def compact(scored):
    """Every clip's rows, without the fit details that repeat per clip."""
    keep = ("model", "joint_set", "baseline", "mean_mm", "last_mm", "resampling", "skipped")
    return [{"clip": c["clip"], "fps": c["fps"], "windows": c["windows"],
             "horizon_ms": c["horizon_ms"], "skipped": c["skipped"],
             "models": [{k: m[k] for k in keep} for m in c["models"]]} for c in scored["clips"]]


def summary(all_picked):
    picked = [p for p in all_picked if "skipped" not in p]
    n = len(picked)
    mean = lambda key: sum(p[key] for p in picked) / max(n, 1)
    better = [min(p["zero_velocity_mm"], p["constant_velocity_mm"]) for p in picked]
    return {"clips": n, "skipped": len(all_picked) - n,
            # Clips too short to judge on: picked by rate and scored on all their windows.
            "picked_by_rate": sum(p.get("picked_on") == "rate" for p in picked),
            "picked_mm": mean("mean_mm"), "zero_velocity_mm": mean("zero_velocity_mm"),
            "constant_velocity_mm": mean("constant_velocity_mm"),
            "better_baseline_per_clip_mm": sum(better) / max(n, 1),
            "beats_both": sum(p["beats_both"] for p in picked),
            # The picked models without their blend with the baselines (docs/viewer.md §3.8).
            "model_alone_mm": mean("model_alone_mm"),
            "model_alone_beats_both": sum(p["model_alone_beats_both"] for p in picked),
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
    per_folder = {f: summary([p for p in picked if os.path.dirname(p["clip"]) == f.rstrip("/")])
                  for f in a.folders}
    report = {"area": "clips", "command": "scripts/bench clips", "folders": a.folders,
              "summary": s, "per_folder": per_folder, "picked": picked, "best_committed_per_clip": best_rows(scored),
              "all": compact(scored)}
    with open(a.out + ".tmp", "w") as f:
        json.dump(report, f, indent=1)
    os.replace(a.out + ".tmp", a.out)
    print("| clips | scored (by rate; skipped) | picked | the model alone | zero-velocity | constant velocity "
          "| pick beats both (alone) | better than the better baseline's mean |")
    print("|---|---|---|---|---|---|---|---|")
    for name, t in list(per_folder.items()) + [("all", s)]:
        print(f"| {name} | {t['clips']} ({t['picked_by_rate']}; {t['skipped']}) | {t['picked_mm']:.1f} mm | "
              f"{t['model_alone_mm']:.1f} mm | "
              f"{t['zero_velocity_mm']:.1f} mm | {t['constant_velocity_mm']:.1f} mm | "
              f"{t['beats_both']} of {t['clips']} ({t['model_alone_beats_both']}) | "
              f"{100 * t['improvement_on_better_mean_baseline']:.1f}% |")
    failing = [p for p in picked if "skipped" not in p and not p["beats_both"]]
    for p in failing:
        print(f"  no better than a baseline: {p['clip']} ({p['picked']} {p['mean_mm']:.1f} mm; "
              f"zero {p['zero_velocity_mm']:.1f}, constant {p['constant_velocity_mm']:.1f})")


if __name__ == "__main__":
    sys.exit(main())
