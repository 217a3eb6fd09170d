#!/usr/bin/env python3
# The window-side measurements of scripts/bench render (issue 4 §5): `mocast view --hidden`
# under one Xvfb server, driven by viewer scripts written here, reading the script report's
# timing block: GUI frame time while playing, start-up to the first frame, and the peak
# resident memory (the child's rusage) with a long clip and 3 models, and both again with
# zero-velocity alone for comparison. One JSON line per measurement.
#   render_gui.py --mocast BIN --clip FILE --model DIR... --round N --work DIR [--frames N]
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

SIZE = (1280, 720)


def start_xvfb():
    """An Xvfb of our own on a free display (-displayfd), so no other run's server is shared."""
    r, w = os.pipe()
    proc = subprocess.Popen(["Xvfb", "-displayfd", str(w), "-screen", "0", "1920x1080x24",
                             "-nolisten", "tcp"], pass_fds=(w,), stderr=subprocess.DEVNULL)
    os.close(w)
    with os.fdopen(r) as f:
        display = f.readline().strip()
    if not display:
        proc.kill()
        sys.exit("render_gui.py: Xvfb did not start")
    return proc, ":" + display


def run_view(args, env, files, steps, name):
    """Runs one scripted viewer; returns (report, seconds from spawn to first frame, max RSS MB)."""
    script = os.path.join(args.work, name + ".json")
    report = os.path.join(args.work, name + "_report.json")
    with open(script, "w") as f:
        json.dump({"steps": steps}, f)
    if os.path.exists(report):
        os.remove(report)
    cmd = [args.mocast, "view", "--hidden", "--window-width", str(SIZE[0]), "--window-height",
           str(SIZE[1]), "--script", script, "--script-report", report] + files
    spawned = time.time()
    proc = subprocess.Popen(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    _, status, usage = os.wait4(proc.pid, 0)
    err = proc.stderr.read().decode(errors="replace")
    proc.stderr.close()
    code = os.waitstatus_to_exitcode(status)
    if code != 0 or not os.path.exists(report):
        return None, None, None, f"exit {code}: {err.strip()[-400:]}"
    with open(report) as f:
        r = json.load(f)
    first = r["timing"]["first_frame_unix_s"] - spawned
    return r, first, usage.ru_maxrss / 1024.0, None  # ru_maxrss is in KiB on Linux


def emit(args, kind, **fields):
    print(json.dumps(dict(impl="mocast", round=args.round, kind=kind, **fields)), flush=True)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--mocast", required=True)
    ap.add_argument("--clip", required=True, help="the 4,000-frame clip")
    ap.add_argument("--model", action="append", default=[], help="checkpoint folders")
    ap.add_argument("--round", type=int, default=0)
    ap.add_argument("--frames", type=int, default=240, help="GUI frames timed while playing")
    ap.add_argument("--work", required=True)
    args = ap.parse_args()
    os.makedirs(args.work, exist_ok=True)

    xvfb, display = start_xvfb()
    try:
        env = dict(os.environ, DISPLAY=display, MESA_GL_VERSION_OVERRIDE="3.3FC",
                   MESA_GLSL_VERSION_OVERRIDE="330")
        env["MOCAST_CONFIG_DIR"] = tempfile.mkdtemp(dir=args.work)  # no user settings leak in
        env.pop("WAYLAND_DISPLAY", None)
        models = args.model + ["zero-velocity"]

        # Start-up: the clip on the command line, one frame shown, then exit, as `mocast view
        # CLIP`: the model it picks is chosen and loaded on a loader thread, after that frame.
        r, first, _, err = run_view(args, env, [args.clip], [{"frames": 1}], "first_frame")
        if err:
            emit(args, "cold_start", error=err)
        else:
            emit(args, "cold_start", seconds=first)

        # GUI frame time and memory: the long clip and 3 models, every forecast computed, then
        # playing (the skeletons move each frame) for --frames frames.
        steps = [{"open": m} for m in models] + [
            {"wait_models": True}, {"wait_forecasts": True}, {"frames": 5}, {"key": "Space"},
            {"frames": args.frames}, {"expect": {"playing": True, "tracks": len(models)}}]
        # --no-pick: the script opens the models; none is picked for the clip beside them.
        r, _, rss, err = run_view(args, env, ["--no-pick", args.clip], steps, "gui")
        if err:
            emit(args, "gui_frame", error=err)
            return 1
        frame_ms = r["timing"]["frame_ms"][-args.frames:]
        # CPU of all the process's threads per frame: above the wall time when llvmpipe's
        # rasterizer threads and the main thread work at once.
        cpu_ms = r["timing"].get("frame_cpu_ms", [])[-args.frames:]
        problems = r["failures"] + (["GL errors"] if r["gl_errors"] else [])
        emit(args, "gui_frame", ms_median=statistics.median(frame_ms),
             ms_mean=statistics.fmean(frame_ms), ms_p90=sorted(frame_ms)[int(0.9 * len(frame_ms))],
             cpu_ms_median=statistics.median(cpu_ms) if cpu_ms else None,
             frames=len(frame_ms), width=SIZE[0], height=SIZE[1], tracks=r["state"]["tracks"],
             problems=problems)
        emit(args, "resident_memory", max_rss_mb=rss, models=models, tracks=r["state"]["tracks"])

        # The same with the onion skin on: each model's and the ground truth's horizon as up to
        # 10 ghosts (scene/onion.h), so 3 models x 10 ghosts and the ground truth's besides.
        # The onion skin goes on before Space starts playing.
        onion_steps = steps[:-3] + [{"command": "toggle-onion"}, {"key": "Space"},
                                    {"frames": args.frames},
                                    {"expect": {"playing": True, "onion": True}}]
        r, _, _, err = run_view(args, env, ["--no-pick", args.clip], onion_steps, "gui_onion")
        if err:
            emit(args, "gui_frame_onion", error=err)
            return 1
        on_ms = r["timing"]["frame_ms"][-args.frames:]
        on_cpu = r["timing"].get("frame_cpu_ms", [])[-args.frames:]
        emit(args, "gui_frame_onion", ms_median=statistics.median(on_ms),
             ms_mean=statistics.fmean(on_ms), ms_p90=sorted(on_ms)[int(0.9 * len(on_ms))],
             cpu_ms_median=statistics.median(on_cpu) if on_cpu else None, frames=len(on_ms),
             width=SIZE[0], height=SIZE[1], tracks=r["state"]["tracks"],
             problems=r["failures"] + (["GL errors"] if r["gl_errors"] else []))

        # The same run with zero-velocity alone (the viewer holds one such track, so 2 skeletons):
        # separates what the GCN path (LibTorch plugin, its threads and batches) adds from what
        # the viewer itself uses, in frame time and RSS.
        zv_steps = [{"open": "zero-velocity"}] + steps[len(models):-1] + [
            {"expect": {"playing": True, "tracks": 1}}]
        r, _, zv_rss, err = run_view(args, env, ["--no-pick", args.clip], zv_steps,
                                     "gui_zero_velocity")
        if err:
            emit(args, "gui_frame_zero_velocity", error=err)
            return 1
        zv_ms = r["timing"]["frame_ms"][-args.frames:]
        zv_cpu = r["timing"].get("frame_cpu_ms", [])[-args.frames:]
        emit(args, "gui_frame_zero_velocity", ms_median=statistics.median(zv_ms),
             cpu_ms_median=statistics.median(zv_cpu) if zv_cpu else None,
             ms_mean=statistics.fmean(zv_ms), frames=len(zv_ms), tracks=r["state"]["tracks"])
        emit(args, "resident_memory_zero_velocity", max_rss_mb=zv_rss, tracks=r["state"]["tracks"])
        return 1 if problems else 0
    finally:
        xvfb.terminate()
        xvfb.wait()


if __name__ == "__main__":
    sys.exit(main())
