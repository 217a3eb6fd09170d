#!/usr/bin/python3
# The distributed-training row of `scripts/bench model`: one epoch of a committed config, capped
# at --windows windows, trained by mocast's C++ trainer (`mocast train --threads T`) and by
# mocast_torch under torchrun (T gloo processes of one thread each) on the same T cores. Both
# sides time their training loop only (data loading, validation and the test eval are left out):
# mocast by its progress bar's final batch/s, mocast_torch by the loop time it records in
# meta.json. With T > 1 the package splits the batch across the ranks (--split-batch), so both
# sides take the same steps of the same global batch. One JSON object per measurement, in
# bench_model's fields, for model_report.py.
#   ddp_bench.py --mocast BIN --threads "1 2" [--round N] [--config C] [--windows N] [--data DIR]
import argparse
import json
import os
import re
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.dirname(HERE)
KIND = "train_epoch_ddp"


def derived_config(base, data_dir, windows, folder):
    """The committed config for one capped epoch, with its data folder made absolute."""
    with open(base) as f:
        c = json.load(f)
    c.update(name=c["name"] + "-bench", epochs=1, max_train_windows=windows,
             data_dir=os.path.abspath(data_dir or os.path.join(os.path.dirname(base), c["data_dir"])))
    c.pop("half_weights", None)
    path = os.path.join(folder, "config.json")
    with open(path, "w") as f:
        json.dump(c, f, indent=1)
    return path, c


def run(cmd, env=None):
    r = subprocess.run(cmd, capture_output=True, text=True, env=env)
    if r.returncode != 0:
        sys.exit("%s failed (%d):\n%s" % (" ".join(cmd), r.returncode, r.stderr[-4000:]))
    return r


def mocast_side(binary, config, c, threads, folder):
    r = run([binary, "train", "--config", config, "--out", os.path.join(folder, "mocast"),
             "--threads", str(threads)], env=dict(os.environ, OMP_NUM_THREADS=str(threads)))
    # The progress bar's last line: "epoch 1/1 [...] 64/64 batches  loss ... mm  9.3 batch/s ..."
    done = re.findall(r"(\d+)/(\d+) batches .*? ([\d.]+) batch/s", r.stderr)
    if not done:
        sys.exit("no progress line from mocast train:\n" + r.stderr[-2000:])
    batches, _, rate = done[-1]
    batches, rate = int(batches), float(rate)
    return {"seconds": batches / rate, "cpu_seconds": None, "iterations": batches,
            "samples": min(c["max_train_windows"], batches * c["batch_size"])}


def package_side(config, c, nproc, folder):
    env = dict(os.environ, PYTHONPATH=os.path.join(SOURCE, "python"), OMP_NUM_THREADS="1")
    out = os.path.join(folder, "ddp-%d" % nproc)
    # --redirects/--tee 2: Debian 12's torch 1.13 under Python 3.11 fails on torchrun's default 0.
    run([sys.executable, "-m", "torch.distributed.run", "--standalone", "--nproc_per_node", str(nproc),
         "--redirects", "2", "--tee", "2", "--log_dir", os.path.join(folder, "logs"),
         "-m", "mocast_torch.train", "--config", config, "--out", out, "--device", "cpu",
         "--threads", "1"] + (["--split-batch"] if nproc > 1 else []), env=env)
    with open(os.path.join(out, "meta.json")) as f:
        h = json.load(f)["training"]["history"][0]
    return {"seconds": h["train_loop_s"], "cpu_seconds": h["train_loop_cpu_s"],
            "iterations": h["train_windows"] // c["batch_size"], "samples": h["train_windows"]}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--mocast", required=True, help="the mocast binary (with its model plugin)")
    ap.add_argument("--threads", default="1 2", help="cores: mocast threads = gloo processes")
    ap.add_argument("--round", type=int, default=0)
    ap.add_argument("--config", default=os.path.join(SOURCE, "configs", "train", "cmu-ltd-3d-10-25.json"))
    ap.add_argument("--data", help="the config's data folder (default: its data_dir)")
    ap.add_argument("--windows", type=int, default=1024, help="training windows in the epoch")
    args = ap.parse_args()
    import torch  # only for its version: the trainer runs in its own processes
    with tempfile.TemporaryDirectory(prefix="mocast-ddp-bench-") as folder:
        config, c = derived_config(args.config, args.data, args.windows, folder)
        preset = c.get("preset", "custom")
        for t in (int(x) for x in args.threads.split()):
            # Alternate which side goes first, as scripts/bench does for the other rows.
            sides = [("mocast", lambda: mocast_side(args.mocast, config, c, t, folder)),
                     ("pytorch", lambda: package_side(config, c, t, folder))]
            for impl, measure in (sides if (args.round + t) % 2 else sides[::-1]):
                m = measure()
                print(json.dumps(dict(impl=impl, round=args.round, threads=t, arch=c["arch"],
                                      preset=preset, kind=KIND, batch=c["batch_size"], **m)), flush=True)
        print(json.dumps(dict(impl="pytorch", kind="versions", torch=torch.__version__, threads=None,
                              round=args.round)), flush=True)


if __name__ == "__main__":
    main()
