#!/usr/bin/env python3
# Turns the JSON lines of bench_render and bench/render_gui.py (all rounds of one scripts/bench
# render run) into the table it prints and bench/results/render.json: medians over rounds, the
# issue 4 §5 targets, what stood in for the models, and the machine the numbers came from.
#   render_report.py RAW.jsonl --out bench/results/render.json [--rounds N --clip-frames N ...]
import argparse
import os
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from motion_report import machine_info, read_lines, verdict, write_json  # noqa: E402  (same machine block)

TARGET_OFFSCREEN_FPS = 120.0  # at 640x480
TARGET_GUI_MS = 8.0
TARGET_GUI_ONION_MS = 12.0  # onion skin on: 3 models x 10 ghosts at 1280x720
TARGET_START_S = 1.5
TARGET_RSS_MB = 400.0


def med(rs, key):
    values = [r[key] for r in rs if r.get(key) is not None]
    return statistics.median(values) if values else None


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("raw")
    ap.add_argument("--out", required=True)
    ap.add_argument("--rounds", type=int)
    ap.add_argument("--frames", type=int)
    ap.add_argument("--clip", help="the generated long clip")
    ap.add_argument("--clip-frames", type=int, help="its frames at the session rate")
    ap.add_argument("--models", help="what the 3 models of the memory run were")
    ap.add_argument("--cxx")
    ap.add_argument("--load-before", type=lambda s: [float(x) for x in s.split()])
    args = ap.parse_args()
    records, errors = read_lines(args.raw)

    offscreen = []
    for size in sorted({(r["width"], r["height"]) for r in records if r["kind"].startswith("offscreen")}):
        for kind in ("offscreen_scene", "offscreen_frame"):
            rs = [r for r in records if r["kind"] == kind and (r["width"], r["height"]) == size]
            if not rs:
                continue
            ms = med(rs, "ms_median")
            offscreen.append({"size": f"{size[0]}x{size[1]}", "kind": kind, "skeletons": rs[0]["skeletons"],
                              "frames_per_round": rs[0]["frames"], "ms_median": ms, "fps": 1000.0 / ms,
                              "cpu_ms_mean_median": med(rs, "cpu_ms_mean"),
                              "ms_median_per_round": [r["ms_median"] for r in rs]})
    gui = [r for r in records if r["kind"] == "gui_frame"]
    start = [r for r in records if r["kind"] == "cold_start"]
    mem = [r for r in records if r["kind"] == "resident_memory"]
    gui_zv = [r for r in records if r["kind"] == "gui_frame_zero_velocity"]
    gui_onion = [r for r in records if r["kind"] == "gui_frame_onion"]
    gui_onion_ms = med(gui_onion, "ms_median")
    mem_zv = [r for r in records if r["kind"] == "resident_memory_zero_velocity"]
    gui_ms, start_s, rss = med(gui, "ms_median"), med(start, "seconds"), med(mem, "max_rss_mb")
    gui_zv_ms, rss_zv = med(gui_zv, "ms_median"), med(mem_zv, "max_rss_mb")
    small = [o for o in offscreen if o["size"] == "640x480"]
    fps640 = min((o["fps"] for o in small), default=None)

    result = {
        "area": "render",
        "machine": machine_info(args),
        "method": {
            "rounds": args.rounds,
            "offscreen": "bench_render: OSMesa (llvmpipe), MESA_GL_VERSION_OVERRIDE=3.3FC; ground truth "
                         "+ 2 zero-velocity tracks (3 skeletons) and the floor via the app's "
                         "OffscreenFrames, analytic edge anti-aliasing (no MSAA), read back each frame; 'scene' = 3D only, 'frame' "
                         "= + legend and caption (what mocast render writes); per-round median over "
                         f"{args.frames} frames after 5 untimed ones, each frame a new start/horizon",
            "gui_frame": "mocast view --hidden under its own Xvfb, 1280x720 window, long clip + 3 "
                         "models, every forecast computed, then playing; the gap between successive "
                         "frames (events, ImGui panels, scene, swap), median of the timed frames",
            "cold_start": "wall time from spawning `mocast view --hidden CLIP` to the end of its first "
                          "frame (the script report's first_frame_unix_s); Xvfb already running, "
                          "the file cache warm after the first round",
            "resident_memory": "peak RSS (rusage ru_maxrss of the child) of the GUI run",
            "gui_frame_onion": "the GUI run with the onion skin on (toggle-onion): 3 models and the "
                               "ground truth, each horizon as up to 10 fading ghosts",
            "zero_velocity_rows": "the GUI run again with zero-velocity alone (the viewer holds "
                                  "one such track: 2 skeletons) instead of the two GCNs + "
                                  "zero-velocity; no LibTorch plugin loaded",
            "clip": args.clip, "clip_frames_session_rate": args.clip_frames,
            "models": args.models,
            "peer": "none: issue 4 §5 names targets only; the viewers docs/viewer.md §1.10 compares with "
                    "(aitviewer, rerun, BVHView) are not Debian packages, so none is run here",
        },
        "offscreen": offscreen,
        "gui_frame": {"ms_median": gui_ms, "ms_median_per_round": [r.get("ms_median") for r in gui],
                      "ms_p90_median": med(gui, "ms_p90"), "runs": gui},
        "gui_frame_onion": {"ms_median": gui_onion_ms,
                            "ms_median_per_round": [r.get("ms_median") for r in gui_onion],
                            "ms_p90_median": med(gui_onion, "ms_p90"),
                            "cpu_ms_median": med(gui_onion, "cpu_ms_median")},
        "gui_frame_zero_velocity": {"ms_median": gui_zv_ms, "ms_median_per_round": [r.get("ms_median") for r in gui_zv]},
        "resident_memory_zero_velocity": {"max_rss_mb_median": rss_zv,
                                          "max_rss_mb_per_round": [r.get("max_rss_mb") for r in mem_zv]},
        "cold_start": {"seconds_median": start_s, "seconds_per_round": [r.get("seconds") for r in start]},
        "resident_memory": {"max_rss_mb_median": rss, "max_rss_mb_per_round": [r.get("max_rss_mb") for r in mem]},
        "targets": {
            "offscreen_fps_640x480": TARGET_OFFSCREEN_FPS, "gui_frame_ms": TARGET_GUI_MS,
            "cold_start_s": TARGET_START_S, "resident_mb": TARGET_RSS_MB,
            "offscreen_met": None if fps640 is None else fps640 >= TARGET_OFFSCREEN_FPS,
            "gui_met": None if gui_ms is None else gui_ms <= TARGET_GUI_MS,
            "gui_onion_frame_ms": TARGET_GUI_ONION_MS,
            "gui_onion_met": None if gui_onion_ms is None else gui_onion_ms <= TARGET_GUI_ONION_MS,
            "cold_start_met": None if start_s is None else start_s <= TARGET_START_S,
            "memory_met": None if rss is None else rss <= TARGET_RSS_MB,
        },
        "errors": errors + [r for r in records if "error" in r],
    }
    line = "-" * 78
    print(f"\nrender, medians of {args.rounds} rounds (no peer: see method.peer)\n{line}")
    print(f"{'measure':<44} {'value':>14} {'target':>16}")
    print(line)
    for o in offscreen:
        print(f"{'offscreen ' + o['kind'][10:] + ' ' + o['size']:<44} "
              f"{o['fps']:>8.1f} fps ({o['ms_median']:.1f} ms, {o['cpu_ms_mean_median']:.1f} ms CPU)"
              + (f"   >= {TARGET_OFFSCREEN_FPS:.0f} fps" if o["size"] == "640x480" else ""))
    fmt = lambda v, s: "-".rjust(int(s.split(".")[0])) if v is None else format(v, s)
    print(f"{'GUI frame (Xvfb, 1280x720, 3 models)':<44} {fmt(gui_ms, '11.2f')} ms {'<= 8 ms':>16}")
    print(f"{'  same, onion skin on (3 models x 10 ghosts)':<44} {fmt(gui_onion_ms, '11.2f')} ms {'<= 12 ms':>16}")
    print(f"{'  same, zero-velocity alone (2 skeletons)':<44} {fmt(gui_zv_ms, '11.2f')} ms")
    print(f"{'start to first frame (mocast view CLIP)':<44} {fmt(start_s, '12.3f')} s {'<= 1.5 s':>16}")
    print(f"{'peak resident memory (long clip, 3 models)':<44} {fmt(rss, '11.1f')} MB {'<= 400 MB':>16}")
    print(f"{'  same, zero-velocity alone (2 skeletons)':<44} {fmt(rss_zv, '11.1f')} MB")
    t = result["targets"]
    print(f"\ntargets: offscreen {verdict(t['offscreen_met'])}; GUI frame {verdict(t['gui_met'])}; "
          f"onion {verdict(t['gui_onion_met'])}; start {verdict(t['cold_start_met'])}; memory {verdict(t['memory_met'])}")
    for e in result["errors"]:
        print(f"error: {e}", file=sys.stderr)
    write_json(args.out, result)
    return 1 if result["errors"] else 0


if __name__ == "__main__":
    sys.exit(main())
