#!/usr/bin/env python3
# Turns the JSON lines of bench_motion and the three.js peer (all rounds of one scripts/bench
# motion run) into the table it prints and bench/results/motion.json: medians over rounds,
# mocast/three.js ratios per file and overall, and the machine the numbers came from.
#   motion_report.py RAW.jsonl --out bench/results/motion.json [--rounds N --min-seconds S ...]
import argparse
import datetime
import json
import os
import platform
import statistics
import subprocess
import sys

MB = 1e6  # MB/s here means 10^6 bytes per second
TARGET_BVH_MB_S = 300.0
TARGET_RATIO = 20.0



def write_json(path, result):
    """Writes the results atomically (a temporary file, then a rename) and says where."""
    tmp = path + ".tmp"
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    with open(tmp, "w") as f:
        json.dump(result, f, indent=2)
        f.write("\n")
    os.replace(tmp, path)
    print(f"\nwrote {path}")

def run(cmd):
    try:
        return subprocess.run(cmd, capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return None


def first_line(text):
    return text.splitlines()[0] if text else None


def machine_info(args):
    cpu = None
    with open("/proc/cpuinfo") as f:
        for line in f:
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    status = run(["git", "status", "--porcelain", "--untracked-files=no"])
    return {
        "nproc": os.cpu_count(),
        "nproc_available": len(os.sched_getaffinity(0)),
        "cpu_model": cpu,
        "kernel": platform.release(),
        "date": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
        "git_revision": run(["git", "rev-parse", "HEAD"]),
        "git_dirty": bool(status) if status is not None else None,
        # run() strips the output, so the first line may have lost its leading status column.
        "git_modified": [l.split(maxsplit=1)[1] for l in status.splitlines()] if status else [],
        "load_average_before": args.load_before,
        "load_average_after": [round(x, 2) for x in os.getloadavg()],
        "compiler": first_line(run([args.cxx, "--version"])) if args.cxx else None,
        "node": run(["node", "--version"]),
    }


def read_lines(path):
    records, errors = [], []
    with open(path) as f:
        for line in f:
            line = line.strip()
            if not line.startswith("{"):
                continue
            r = json.loads(line)
            (errors if "error" in r else records).append(r)
    return records, errors


def group(records, impl, kind):
    """file -> list of records of one implementation and kind, in round order."""
    out = {}
    for r in records:
        if r["impl"] == impl and r["kind"] == kind:
            out.setdefault(r["file"], []).append(r)
    for rs in out.values():
        rs.sort(key=lambda r: r["round"])
    return out


def median_of(rs, key):
    values = [r[key] for r in rs if key in r]
    return statistics.median(values) if values else None


def summary(rs):
    seconds = [r["seconds"] for r in rs]
    cpu = [r["cpu_seconds"] for r in rs if "cpu_seconds" in r]
    return {
        "seconds_median": statistics.median(seconds),
        "seconds_per_round": seconds,
        "cpu_seconds_median": statistics.median(cpu) if cpu else None,
        "cpu_seconds_per_round": cpu,
        "system_seconds_median": median_of(rs, "system_seconds"),
        "page_faults_median": median_of(rs, "page_faults"),
        "repetitions": len(seconds),
        "iterations_per_round": [r["iterations"] for r in rs],
    }


def mb_s(nbytes, seconds):
    return nbytes / MB / seconds if seconds else None


def parse_rows(records, kind, data_dir, with_peer=True):
    mine = group(records, "mocast", kind)
    peer = group(records, "threejs", kind) if with_peer else {}
    rows = []
    for file in sorted(mine):
        nbytes = mine[file][0]["bytes"]
        m = summary(mine[file])
        row = {"file": display_name(file, data_dir), "bytes": nbytes,
               "frames": mine[file][0].get("frames"),
               "mocast_mb_s": mb_s(nbytes, m["seconds_median"]),
               "mocast_cpu_mb_s": mb_s(nbytes, m["cpu_seconds_median"]), "mocast": m}
        if with_peer:
            row["threejs_mb_s"] = None
            row["ratio"] = None
            if file in peer:
                t = summary(peer[file])
                row["threejs_mb_s"] = mb_s(nbytes, t["seconds_median"])
                row["ratio"] = t["seconds_median"] / m["seconds_median"]
                row["threejs"] = t
                # The same ratio per round (mocast and peer of one round ran back to back).
                by_round = {r["round"]: r["seconds"] for r in mine[file]}
                row["ratio_per_round"] = [p["seconds"] / by_round[p["round"]]
                                          for p in peer[file] if p["round"] in by_round]
        rows.append(row)
    return rows


def overall(rows, with_peer=True):
    """Total MB over total median time, for mocast and (on the files both read) the peer."""
    out = {"files": len(rows), "bytes": sum(r["bytes"] for r in rows)}
    out["mocast_mb_s"] = mb_s(out["bytes"], sum(r["mocast"]["seconds_median"] for r in rows))
    out["mocast_cpu_mb_s"] = mb_s(out["bytes"], sum(r["mocast"]["cpu_seconds_median"] for r in rows))
    if with_peer:
        both = [r for r in rows if r.get("threejs")]
        nbytes = sum(r["bytes"] for r in both)
        mine = sum(r["mocast"]["seconds_median"] for r in both)
        theirs = sum(r["threejs"]["seconds_median"] for r in both)
        out["threejs_files"] = len(both)
        out["threejs_mb_s"] = mb_s(nbytes, theirs) if both else None
        out["ratio"] = theirs / mine if both else None
    return out


def display_name(path, data_dir):
    path = os.path.abspath(path)
    if data_dir and path.startswith(os.path.abspath(data_dir) + os.sep):
        return os.path.relpath(path, data_dir)
    return os.path.relpath(path)


def fmt(v, spec):
    return "-" if v is None else format(v, spec)


def print_table(result):
    line = "-" * 98
    print(f"\nBVH parse, single thread, in memory (MB = 10^6 bytes; medians of "
          f"{result['method']['rounds']} interleaved rounds; ratio = mocast / three.js, wall "
          f"clock; on-CPU = mocast's thread CPU time)")
    print(line)
    print(f"{'file':<44} {'MB':>7} {'mocast MB/s':>11} {'(on-CPU)':>11} {'three.js MB/s':>13} "
          f"{'ratio':>7}")
    print(line)
    bvh = result["bvh"]
    for r in bvh["files"] + ([result["bvh_big"]] if result.get("bvh_big") else []):
        name = os.path.basename(r["file"])
        print(f"{name[:44]:<44} {r['bytes'] / MB:>7.2f} {fmt(r['mocast_mb_s'], '11.1f')} "
              f"{fmt(r['mocast_cpu_mb_s'], '11.1f')} {fmt(r.get('threejs_mb_s'), '13.2f')} "
              f"{fmt(r.get('ratio'), '6.1f')}x")
    print(line)
    o = bvh["overall"]
    print(f"{'overall (' + str(o['files']) + ' shared files, total MB / total time)':<44} "
          f"{o['bytes'] / MB:>7.2f} {fmt(o['mocast_mb_s'], '11.1f')} "
          f"{fmt(o['mocast_cpu_mb_s'], '11.1f')} {fmt(o.get('threejs_mb_s'), '13.2f')} "
          f"{fmt(o.get('ratio'), '6.1f')}x")
    h = result.get("h36m_expmap")
    if h:
        o = h["overall"]
        print(f"\nH3.6M exp-map parse: {o['files']} files, {o['bytes'] / MB:.1f} MB, "
              f"{fmt(o['mocast_mb_s'], '.1f')} MB/s ({fmt(o['mocast_cpu_mb_s'], '.1f')} on-CPU; "
              f"total MB / total median time)")
    for r in result.get("fk", []):
        print(f"FK {os.path.basename(r['file'])}: {r['frames']} frames x {r['joints']} joints, "
              f"{r['frames_per_s']:,.0f} frames/s ({r['frames_per_s_cpu']:,.0f} on-CPU)")
    t = result["targets"]
    print(f"\ntargets (overall row and the ~100 MB file): BVH >= {TARGET_BVH_MB_S:.0f} MB/s: "
          f"{verdict(t['bvh_mb_s_met'])}; >= {TARGET_RATIO:.0f}x three.js: {verdict(t['ratio_met'])}")
    for key, what in (("files_below_mb_s", f"below {TARGET_BVH_MB_S:.0f} MB/s"),
                      ("files_below_ratio", f"below {TARGET_RATIO:.0f}x")):
        if t[key]:
            print(f"  files {what}: {', '.join(os.path.basename(f) for f in t[key])}")


def verdict(met):
    return "n/a" if met is None else ("met" if met else "NOT met")


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("raw")
    ap.add_argument("--out", required=True)
    ap.add_argument("--data-dir")
    ap.add_argument("--rounds", type=int)
    ap.add_argument("--min-seconds", type=float)
    ap.add_argument("--peer-big-rounds", type=int)
    ap.add_argument("--big-source")
    ap.add_argument("--three-version")
    ap.add_argument("--cxx")
    ap.add_argument("--load-before", type=lambda s: [float(x) for x in s.split()])
    args = ap.parse_args()

    records, errors = read_lines(args.raw)
    bvh_rows = parse_rows(records, "bvh_parse", args.data_dir)
    big_rows = parse_rows(records, "bvh_parse_big", args.data_dir)
    expmap_rows = parse_rows(records, "expmap_parse", args.data_dir, with_peer=False)
    fk = []
    for file, rs in sorted(group(records, "mocast", "fk").items()):
        s = summary(rs)
        fk.append({"file": display_name(file, args.data_dir), "frames": rs[0]["frames"],
                   "joints": rs[0]["joints"], "frames_per_s": rs[0]["frames"] / s["seconds_median"],
                   "frames_per_s_cpu": rs[0]["frames"] / s["cpu_seconds_median"],
                   "mocast": s})

    bvh_overall = overall(bvh_rows)
    big = big_rows[0] if big_rows else None
    if big:
        big["source"] = args.big_source
    bvh_speeds = [bvh_overall["mocast_mb_s"]] + ([big["mocast_mb_s"]] if big else [])
    ratios = [bvh_overall.get("ratio")] + ([big["ratio"]] if big and big.get("ratio") else [])
    result = {
        "area": "motion",
        "machine": machine_info(args),
        "method": {
            "rounds": args.rounds,
            "min_seconds_per_sample": args.min_seconds,
            "threejs_big_file_rounds": args.peer_big_rounds,
            "statistic": "per file: median over rounds of the mean time per call in that round's "
                         "batch; overall: total bytes / sum of the per-file medians",
            "interleaving": "each round runs bench_motion and the three.js peer back to back, "
                            "alternating which goes first",
            "timing": "files read into memory first; only parseBvh / BVHLoader.parse / "
                      "parseExpmap / forwardKinematics is timed; one calibration call, then a "
                      "batch lasting at least min_seconds (the ~100 MB file: one call per round)",
            "mb": "10^6 bytes",
            "threejs": f"three@{args.three_version} examples/jsm/loaders/BVHLoader.js, node "
                       f"{run(['node', '--version'])}",
        },
        "bvh": {"files": bvh_rows, "overall": bvh_overall},
        "bvh_big": big,
        "h36m_expmap": {"files": expmap_rows, "overall": overall(expmap_rows, with_peer=False)}
        if expmap_rows else None,
        "fk": fk,
        "targets": {
            "bvh_mb_s": TARGET_BVH_MB_S,
            "ratio_vs_threejs": TARGET_RATIO,
            "bvh_mb_s_met": all(v is not None and v >= TARGET_BVH_MB_S for v in bvh_speeds),
            "ratio_met": None if any(r is None for r in ratios)
            else all(r >= TARGET_RATIO for r in ratios),
            "judged_on": "the overall row (11 shared files) and the ~100 MB file",
            "files_below_mb_s": [r["file"] for r in bvh_rows if r["mocast_mb_s"] < TARGET_BVH_MB_S],
            "files_below_ratio": [r["file"] for r in bvh_rows
                                  if r.get("ratio") is not None and r["ratio"] < TARGET_RATIO],
        },
        "errors": errors,
    }
    print_table(result)
    for e in errors:
        print(f"error: {e['impl']} {e['kind']} {e['file']}: {e['error']}", file=sys.stderr)

    write_json(args.out, result)
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
