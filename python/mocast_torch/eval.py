"""`python3 -m mocast_torch.eval --checkpoint DIR [--checkpoint DIR ...] --data DIR [--json]`:
the package's own ltd8 evaluation of checkpoint folders (mocast's or this package's), MPJPE per
action in mm at 80/160/320/400 ms (+560/1000 ms for 25-frame models), as `mocast eval` prints it.
"""
import argparse
import json
import sys

import torch

from . import checkpoint, joint_sets, protocol, scoring


def evaluate(checkpoints, data_dir, device="cpu"):
    dataset = protocol.dataset_of_folder(data_dir)
    loaded = [checkpoint.load_model(d, device)[:2] for d in checkpoints]
    input_ns = {meta["input_n"] for _, meta in loaded}
    if len(input_ns) != 1:
        raise ValueError("models observe different numbers of frames; evaluate them apart")
    for d, (_, meta) in zip(checkpoints, loaded):
        if joint_sets.DATASET_OF_SET.get(meta["joint_set"]) != dataset:
            raise ValueError(f"{d}: checkpoint predicts {meta['joint_set']}; this data is {dataset}")
    test_set = protocol.TestSet(dataset, data_dir, input_ns.pop())
    output_n = max(meta["output_n"] for _, meta in loaded)
    rows = []
    for model, meta in loaded:
        t = scoring.evaluate_model(model, meta, test_set, device)
        # A shorter model has no value past its own horizon.
        width = len(scoring.horizon_frames(output_n))
        for r in t["rows"]:
            r["mpjpe_mm"] += [None] * (width - len(r["mpjpe_mm"]))
        rows += t["rows"]
    joints = {"h36m": 32, "cmu": 38}[dataset]
    return {"protocol": "ltd8", "dataset": dataset, "horizons_ms": scoring.horizon_ms(output_n),
            "rows": rows, "actions": test_set.actions, "incomplete_actions": test_set.incomplete,
            "missing_files": test_set.missing_files, "precision": "float32",
            "note": "MPJPE in mm averaged over all %d skeleton joints (LearnTrajDep's convention); "
                    "%d test windows" % (joints, len(test_set.windows))}


def print_table(result, data_dir):
    print(f"protocol {result['protocol']} on {result['dataset']} ({data_dir})\n{result['note']}")
    if result["incomplete_actions"]:
        print("not evaluated, files missing from the data: " + " ".join(result["incomplete_actions"]))
    actions = result["actions"] + ["average"]
    aw = max([24] + [len(a) for a in actions])
    mw = max([36] + [len(r["model"]) for r in result["rows"]])
    print("\n%-*s %-*s" % (aw, "action", mw, "model")
          + "".join(" %5dms" % ms for ms in result["horizons_ms"]))
    for action in actions:
        for r in result["rows"]:
            if r["action"] == action:
                print("%-*s %-*s" % (aw, action, mw, r["model"])
                      + "".join(" %7.1f" % v if v is not None else " %7s" % "-" for v in r["mpjpe_mm"]))
        print()


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python3 -m mocast_torch.eval", description=__doc__.split("\n\n")[0])
    ap.add_argument("--checkpoint", action="append", required=True, help="a checkpoint folder (repeat)")
    ap.add_argument("--data", required=True, help="an H3.6M folder (S5 is the test subject) or a CMU one")
    ap.add_argument("--json", action="store_true", help="print {protocol, horizons_ms, rows, ...}")
    ap.add_argument("--device", default="cpu", choices=["cpu", "cuda"])
    ap.add_argument("--threads", type=int, help="intra-op threads")
    args = ap.parse_args(argv)
    if args.threads:
        torch.set_num_threads(args.threads)
    try:
        result = evaluate(args.checkpoint, args.data, args.device)
    except (OSError, ValueError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    if args.json:
        print(json.dumps(result, indent=1))
    else:
        print_table(result, args.data)
    return 0


if __name__ == "__main__":
    sys.exit(main())
