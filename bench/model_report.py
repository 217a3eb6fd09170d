#!/usr/bin/env python3
# Turns the JSON lines of bench_model, bench/model_peer.py and bench/ddp_bench.py (all rounds of
# one scripts/bench model run) into the table it prints and bench/results/model.json: medians over rounds per
# (threads, preset, arch, measure), mocast/PyTorch ratios, the issue 3 §6 targets and the machine.
#   model_report.py RAW.jsonl --out bench/results/model.json [--rounds N --min-seconds S ...]
import argparse
import os
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from motion_report import machine_info, read_lines, verdict, write_json  # noqa: E402  (same machine block)

KINDS = ["train_b16", "train_b256", "eval_b1_step", "eval_b1", "eval_b256", "rolling_1500",
         # The same in bfloat16 matrix products (mocast --precision bfloat16, the viewer's
         # default on a CPU with AVX512_BF16; PyTorch under torch.autocast("cpu", bfloat16)).
         "eval_b1_bf16", "eval_b256_bf16", "rolling_1500_bf16",
         # Both models at once, each on a thread of its own with half the threads, as the viewer
         # forecasts with two threads or more (mocast only; PyTorch's figure is its two
         # rolling_1500 rows added: torch.set_num_threads has no per-thread team size).
         "rolling_1500_both", "rolling_1500_both_bf16",
         # BVH collection (bench_model --bvh-config; mocast only): its load, frames/s at 25 Hz,
         # and training on its real windows.
         "bvh_load", "train_bvh_b16",
         # One capped epoch of a committed config (bench/ddp_bench.py): `mocast train` on T
         # threads beside mocast_torch under torchrun, T gloo processes of one thread.
         "train_epoch_ddp"]
TARGET_TRAIN_RATIO = 2.0      # training samples/s >= 2x PyTorch
TARGET_LATENCY_MS = 2.5       # eval latency at batch 1
TARGET_ROLLING_S = 3.0        # every window of a 1,500-frame clip
TARGET_SIMLPE_LATENCY_MS = 0.5  # siMLPe's rolled 25 frames at batch 1, one thread (issue 20)


def side(rs):
    if not rs:
        return None
    rs = sorted(rs, key=lambda r: r["round"])
    seconds = [r["seconds"] for r in rs]
    cpu = [r["cpu_seconds"] for r in rs]
    med = statistics.median(seconds)
    samples = rs[0]["samples"]
    known = None not in cpu  # mocast train's loop CPU time is not measured (ddp_bench.py)
    return {"seconds_median": med, "seconds_per_round": seconds,
            "cpu_seconds_median": statistics.median(cpu) if known else None,
            "cpu_seconds_per_round": cpu,
            "iterations_per_round": [r["iterations"] for r in rs],
            "samples_per_s": samples / med, "ms": 1000 * med}


def rows(records):
    keys = sorted({(r["threads"], r["preset"], r["arch"], r["kind"]) for r in records
                   if r["kind"] in KINDS},
                  # The BVH-collection rows after the presets of each thread count.
                  key=lambda k: (k[0], k[1] == "bvh-collection", k[1], k[2], KINDS.index(k[3])))
    out = []
    for threads, preset, arch, kind in keys:
        pick = lambda impl: [r for r in records if r["impl"] == impl and r["threads"] == threads
                             and r["preset"] == preset and r["arch"] == arch and r["kind"] == kind]
        m, p = side(pick("mocast")), side(pick("pytorch"))
        row = {"threads": threads, "preset": preset, "arch": arch, "measure": kind,
               "batch": pick("mocast")[0]["batch"] if m else None,
               "samples": (pick("mocast") or pick("pytorch"))[0]["samples"],
               "mocast": m, "pytorch": p,
               # > 1 means mocast is faster (PyTorch time / mocast time).
               "speedup": p["seconds_median"] / m["seconds_median"] if m and p else None,
               # The same on process CPU time (all threads): what the work costs, without the
               # waits for a core that a loaded machine adds to the wall time.
               "speedup_cpu": p["cpu_seconds_median"] / m["cpu_seconds_median"]
               if m and p and p["cpu_seconds_median"] and m["cpu_seconds_median"] else None}
        out.append(row)
    for row in out:
        if row["arch"] == "both" and row["pytorch"] is None and row["mocast"]:
            in_turn = [r["pytorch"] for r in out if r["threads"] == row["threads"]
                       and r["preset"] == row["preset"] and r["arch"] in ("ltd", "dense")
                       and r["measure"] == row["measure"].replace("_both", "") and r["pytorch"]]
            if len(in_turn) == 2:
                seconds = sum(p["seconds_median"] for p in in_turn)
                cpu = sum(p["cpu_seconds_median"] for p in in_turn)
                row["pytorch"] = {"seconds_median": seconds, "cpu_seconds_median": cpu,
                                  "samples_per_s": row["samples"] / seconds, "ms": 1000 * seconds,
                                  "from": "its ltd and dense rolling rows, one after the other"}
                row["speedup"] = seconds / row["mocast"]["seconds_median"]
                row["speedup_cpu"] = cpu / row["mocast"]["cpu_seconds_median"]
    return out


def simlpe_targets(table):
    """siMLPe (issue 20): the rolled 25 frames at batch 1 on one thread against 0.5 ms, and what
    one network call and the whole clip's rolling forecast cost, per thread count."""
    rows = [r for r in table if r["arch"] == "simlpe" and r["mocast"]]
    by = lambda kind: {f"{r['threads']}t": r["mocast"]["ms"] for r in rows if r["measure"] == kind}
    one_thread = [r for r in rows if r["measure"] == "eval_b1" and r["threads"] == 1]
    return {
        "simlpe_latency_b1_ms": TARGET_SIMLPE_LATENCY_MS,
        "simlpe_latency_met": all(r["mocast"]["ms"] <= TARGET_SIMLPE_LATENCY_MS
                                  for r in one_thread) if one_thread else None,
        "simlpe_latency_met_cpu": all(1000 * r["mocast"]["cpu_seconds_median"] <= TARGET_SIMLPE_LATENCY_MS
                                      for r in one_thread) if one_thread else None,
        "simlpe_rolled_b1_ms": by("eval_b1"),
        "simlpe_step_b1_ms": by("eval_b1_step"),
        "simlpe_rolling_1500_s": {k: v / 1000 for k, v in by("rolling_1500").items()},
    }


def targets(table):
    t = gcn_targets([r for r in table if r["arch"] != "simlpe"])
    t.update(simlpe_targets(table))
    return t


def gcn_targets(table):
    def get(kind, threads=None):
        return [r for r in table if r["measure"] == kind and (threads is None or r["threads"] == threads)]
    train = get("train_b16") + get("train_b256")
    lat = get("eval_b1")
    rolling = get("rolling_1500")
    lat_bf16 = get("eval_b1_bf16")
    rolling_bf16 = get("rolling_1500_bf16")

    def in_turn(rs):  # the two architectures' rolling times added, per preset and threads
        return {f"{t}t {pr}": sum(r["mocast"]["seconds_median"] for r in rs
                                  if r["threads"] == t and r["preset"] == pr and r["mocast"])
                for t, pr in sorted({(r["threads"], r["preset"]) for r in rs})}

    def both_models(rs, together):  # what the viewer takes: side by side where measured
        out = in_turn(rs)
        for r in together:
            if r["mocast"]:
                out[f"{r['threads']}t {r['preset']}"] = r["mocast"]["seconds_median"]
        return out
    return {
        "training_speedup_vs_pytorch": TARGET_TRAIN_RATIO,
        "training_met": all(r["speedup"] is not None and r["speedup"] >= TARGET_TRAIN_RATIO
                            for r in train) if train else None,
        "training_below": [f"{r['threads']}t {r['preset']} {r['arch']} {r['measure']}"
                           for r in train if r["speedup"] is None or r["speedup"] < TARGET_TRAIN_RATIO],
        # The same two judged on process CPU time, which the machine's load does not inflate.
        "training_met_cpu": all(r["speedup_cpu"] is not None and r["speedup_cpu"] >= TARGET_TRAIN_RATIO
                                for r in train) if train else None,
        "latency_b1_ms": TARGET_LATENCY_MS,
        "latency_met": all(r["mocast"]["ms"] <= TARGET_LATENCY_MS for r in lat if r["mocast"]) if lat else None,
        "latency_above": [f"{r['threads']}t {r['preset']} {r['arch']}: {r['mocast']['ms']:.2f} ms"
                          for r in lat if r["mocast"] and r["mocast"]["ms"] > TARGET_LATENCY_MS],
        "latency_met_cpu": all(1000 * r["mocast"]["cpu_seconds_median"] <= TARGET_LATENCY_MS
                               for r in lat if r["mocast"]) if lat else None,
        "rolling_s": TARGET_ROLLING_S,
        "rolling_both_models_s": both_models(rolling, get("rolling_1500_both")),
        "rolling_both_models_in_turn_s": in_turn(rolling),
        # bfloat16 matrix products (absent on a CPU without AVX512_BF16).
        "latency_met_bf16": all(r["mocast"]["ms"] <= TARGET_LATENCY_MS for r in lat_bf16
                                if r["mocast"]) if lat_bf16 else None,
        "latency_above_bf16": [f"{r['threads']}t {r['preset']} {r['arch']}: {r['mocast']['ms']:.2f} ms"
                               for r in lat_bf16 if r["mocast"] and r["mocast"]["ms"] > TARGET_LATENCY_MS],
        "rolling_both_models_s_bf16": both_models(rolling_bf16, get("rolling_1500_both_bf16")),
        "rolling_both_models_in_turn_s_bf16": in_turn(rolling_bf16),
    }


def fmt(v, spec):
    width = int(spec.split(".")[0] or 0)
    return "-".rjust(width) if v is None else format(v, spec)


def print_table(result):
    line = "-" * 100
    print(f"\nGCN speed, mocast (LibTorch C++) vs PyTorch {result['method']['pytorch']} (python3-torch); "
          f"medians of {result['method']['rounds']} interleaved rounds; speedup = PyTorch time / mocast time, wall clock; (CPU) = the same on process CPU time")
    print(line)
    print(f"{'thr':>3} {'preset':<14} {'arch':<6} {'measure':<18} {'mocast':>16} {'PyTorch':>16} "
          f"{'speedup':>8} {'(CPU)':>7}  unit")
    print(line)
    for r in result["rows"]:
        unit = "samples/s" if r["measure"].startswith(("train", "eval_b256")) else "ms"
        if r["measure"].startswith("rolling_1500"):
            unit = "s (all windows)"
        if r["measure"] == "bvh_load":
            unit = "frames/s"
        def value(s):
            if s is None:
                return None
            if unit in ("samples/s", "frames/s"):
                return s["samples_per_s"]
            return s["ms"] if unit == "ms" else s["seconds_median"]
        print(f"{r['threads']:>3} {r['preset']:<14} {r['arch']:<6} {r['measure']:<18} "
              f"{fmt(value(r['mocast']), '16.2f')} {fmt(value(r['pytorch']), '16.2f')} "
              f"{fmt(r['speedup'], '7.2f')}x {fmt(r['speedup_cpu'], '6.2f')}x  {unit}")
    t = result["targets"]
    print(f"\ntargets: training >= {TARGET_TRAIN_RATIO:.0f}x PyTorch: {verdict(t['training_met'])} "
          f"(on CPU time: {verdict(t['training_met_cpu'])}); latency at batch 1 <= "
          f"{TARGET_LATENCY_MS} ms: {verdict(t['latency_met'])} (on CPU time: "
          f"{verdict(t['latency_met_cpu'])})")
    def in_turn_note(k, key):
        v = t[key].get(k)
        return f"; one after the other {v:.2f} s" if v is not None else ""
    for k, v in t["rolling_both_models_s"].items():
        print(f"  rolling prediction, both models, {k}: {v:.2f} s (target <= {TARGET_ROLLING_S:.0f} s: "
              f"{verdict(v <= TARGET_ROLLING_S)}{in_turn_note(k, 'rolling_both_models_in_turn_s')})")
    if t["simlpe_latency_met"] is not None:
        print(f"siMLPe, rolled 25 frames at batch 1 on one thread <= {TARGET_SIMLPE_LATENCY_MS} ms: "
              f"{verdict(t['simlpe_latency_met'])} (on CPU time: {verdict(t['simlpe_latency_met_cpu'])}); "
              + ", ".join(f"{k} {v:.3f} ms" for k, v in t["simlpe_rolled_b1_ms"].items())
              + "; one call " + ", ".join(f"{k} {v:.3f} ms" for k, v in t["simlpe_step_b1_ms"].items())
              + "; rolling over the clip " + ", ".join(f"{k} {v:.2f} s" for k, v in t["simlpe_rolling_1500_s"].items()))
    if t["latency_met_bf16"] is not None:
        print(f"bfloat16 matrix products: latency at batch 1 <= {TARGET_LATENCY_MS} ms: "
              f"{verdict(t['latency_met_bf16'])}")
    for k, v in t["rolling_both_models_s_bf16"].items():
        print(f"  rolling prediction in bfloat16, both models, {k}: {v:.2f} s (target <= "
              f"{TARGET_ROLLING_S:.0f} s: {verdict(v <= TARGET_ROLLING_S)}"
              f"{in_turn_note(k, 'rolling_both_models_in_turn_s_bf16')})")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--area", default="model", help="the area name in the JSON (model, model-ddp)")
    ap.add_argument("raw")
    ap.add_argument("--out", required=True)
    ap.add_argument("--rounds", type=int)
    ap.add_argument("--min-seconds", type=float)
    ap.add_argument("--cxx")
    ap.add_argument("--load-before", type=lambda s: [float(x) for x in s.split()])
    args = ap.parse_args()

    records, errors = read_lines(args.raw)
    versions = [r for r in records if r["kind"] == "versions"]
    records = [r for r in records if r["kind"] != "versions"]
    table = rows(records)
    machine = machine_info(args)
    machine.pop("node", None)
    result = {
        "area": args.area,
        "machine": machine,
        "method": {
            "rounds": args.rounds,
            "min_seconds_per_sample": args.min_seconds,
            "pytorch": versions[0]["torch"] if versions else None,
            "models": "each preset's shipped config (configs/train/DATASET-ARCH-3d-IN-OUT.json: "
                      "hidden, blocks, growth, dropout), on both sides; untrained (seed 1); siMLPe "
                      "(preset h36m-3d-50-25): 48 blocks, 66 features, 50 frames, seeded random "
                      "weights (both sides), float32",
            "simlpe": "eval_b1_step = one network call (50 frames in metres -> 10); eval_b1 / "
                      "eval_b256 = the rolled 25 frames from mm (three calls); rolling_1500 = "
                      "every window start of the clip; mocast: SimlpeNet::step and "
                      "SimlpePredictor::predictNodes; PyTorch: mocast_torch.simlpe under "
                      "torch.no_grad(); no training rows (mocast imports siMLPe, it does not "
                      "train it)",
            "data": "a synthetic smooth 1,500-frame node trajectory (the same formula both sides); "
                    "training windows start every 7 frames",
            "training": "the trainer's step: DCT -> net (train mode, dropout) -> IDCT -> LTD loss, "
                        "Adam 5e-4, gradient-norm clip 1; samples/s = batch / median step time",
            "eval": "mocast: GcnPredictor::predictNodes (NoGradGuard); PyTorch: pad -> DCT -> "
                    "model.eval() -> IDCT under torch.no_grad(); latency = one call at batch 1",
            "heap": "mocast runs with the heap policy of `mocast train` and `mocast eval` "
                    "(model/heap_policy.h: freed memory stays in the heap); PyTorch with glibc's "
                    "defaults, as python3 runs it",
            "bf16": "rows ending _bf16: mocast with --precision bfloat16 (graph-convolution GEMMs "
                    "on bfloat16 copies of the weights, float32 accumulation, BN/activations/DCT in "
                    "float32); PyTorch under torch.autocast('cpu', dtype=torch.bfloat16); only on a "
                    "CPU with AVX512_BF16",
            "rolling_1500": "every window start of the 1,500-frame clip, observed frames in, future "
                            "out, in batches of 256, one timed pass per round",
            "bvh_collection": "mocast only (PyTorch has no BVH loader here): the training files of "
                              "configs/train/bandai-ltd-own-tiny.json with the collection's own "
                              "joints (60 nodes); bvh_load = the trainer's load of those files "
                              "(own joint set, MappedMotion at 25 Hz), frames/s; train_bvh_b16 = "
                              "the trainer's step at batch 16 on their windows, batch filled from "
                              "the sequences each step, default network (hidden 256, 12 stages)",
            "threads": "at::set_num_threads(T) + set_num_interop_threads(1) in bench_model; "
                       "torch.set_num_threads(T) + set_num_interop_threads(1) in the peer",
            "interleaving": "each round runs bench_model and model_peer.py back to back per thread "
                            "count, alternating which goes first",
            "timing": "one untimed call (three before batch-256 training steps: until the heap "
                      "has grown to a step's peak, steps fault fresh pages in), then calls until "
                      "min_seconds pass (at least 5/1 training steps at batch 16/256, 20/1 eval "
                      "calls at batch 1/256)",
            "train_epoch_ddp": "bench/ddp_bench.py: one epoch of configs/train/cmu-ltd-3d-10-25.json "
                               "capped at 1,024 windows (max_train_windows), batch 16, on T cores: "
                               "mocast = `mocast train --threads T` (samples / training-loop time "
                               "from its progress bar's final batch/s, 0.1 batch/s resolution; no "
                               "CPU time); pytorch = mocast_torch under torchrun with T gloo "
                               "processes of one thread each, --split-batch for T > 1 (so the same "
                               "global batch 16 and the same steps; 8 windows per rank), loop time "
                               "between barriers on rank 0; data loading, validation and the test "
                               "eval left out on both sides",
            "rolling_1500_both": "with 2+ threads: both models at once, each on a thread of its own "
                                 "with half the threads (model/thread_budget.h), as the viewer "
                                 "forecasts; the rolling targets use it where measured, the "
                                 "*_in_turn_s sums otherwise; PyTorch: its two rolling rows added",
        },
        "rows": table,
        "targets": targets(table),
        "errors": errors,
    }
    print_table(result)
    write_json(args.out, result)
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
