"""The command lines of tests/reference/{gcn_reference,protocol_reference,fk_h36m}.py, which
mocast's C++ tests run as subprocesses: each script is a thin entry point into these functions.
Everything prints one JSON object on stdout.

  gcn_reference.py fixtures OUTDIR                       fixtures.py's files
  gcn_reference.py run-checkpoint CKPT_DIR IN.pt OUT.pt ...  {CKPT_DIR: {keys, dtypes}}
  gcn_reference.py predict CKPT_DIR CLIP START           {predicted_mm, ground_truth_mm}
  protocol_reference.py randint SEED:LOW:HIGH:COUNT ...  {"SEED:LOW:HIGH:COUNT": [...]}
  protocol_reference.py dct N                            LTD's get_dct_matrix: dct, idct
  protocol_reference.py windows DATA_DIR                 H3.6M S5 and CMU test windows
  protocol_reference.py make-fixture DIR                 a tiny H3.6M + CMU dataset
  protocol_reference.py score DATA_DIR h36m|cmu OUTPUT_N MPJPE of zero- and constant-velocity
  simlpe_reference.py fixtures WEIGHTS DATA_DIR OUTDIR      simlpe.fixtures' files
  simlpe_reference.py eval WEIGHTS DATA_DIR [hri256|ltd8]  the authors' evaluation, mocast's table
  fk_h36m.py FILE [--dataset h36m|cmu] [--frames 0,1,10] [--all]
      {dataset, frames, frame_count_25hz, positions_mm ([frame][joint][3], mm)} at 25 Hz
"""
import argparse
import json
import sys

from . import dct, fixtures, fk, joint_sets, predict, protocol, scoring, simlpe, skeletons, synthetic


def emit(result):
    json.dump(result, sys.stdout)
    sys.stdout.write("\n")


def gcn_main(a):
    if len(a) == 2 and a[0] == "fixtures":
        fixtures.fixtures(a[1])
    elif len(a) >= 4 and (len(a) - 1) % 3 == 0 and a[0] == "run-checkpoint":
        emit(fixtures.run_checkpoints([a[i:i + 3] for i in range(1, len(a), 3)]))
    elif len(a) == 4 and a[0] == "predict":
        emit(predict.forecast(a[1], a[2], int(a[3])))
    else:
        sys.exit("usage: gcn_reference.py fixtures OUTDIR | run-checkpoint CKPT_DIR INPUT.pt OUTPUT.pt ... | "
                 "predict CKPT_DIR CLIP START")


def score(data_dir, dataset, output_n, input_n=10):
    """Zero- and constant-velocity on a test set: per action, the average, and every window."""
    test_set = protocol.TestSet(dataset, data_dir, input_n)
    used = joint_sets.used_joints(dataset)
    out = {"actions": test_set.actions, "horizons": scoring.horizon_frames(output_n)}
    for name in ("zero-velocity", "constant-velocity"):
        errors = []
        for _, _, _, first, s in test_set.windows:
            seq = test_set.sequences[s]
            future = scoring.baseline_future(seq[first:first + input_n, used], output_n, name)
            errors.append(scoring.window_errors(seq, first, input_n, output_n, dataset, future))
        t = scoring.table(name, test_set, output_n, errors)
        per_action = {r["action"]: r["mpjpe_mm"] for r in t["rows"]}
        out[name] = {"per_action": per_action, "per_window": [e.tolist() for e in errors]}
    return out


def protocol_main(a):
    if len(a) >= 2 and a[0] == "randint":
        result = protocol.randint_table(a[1:])
    elif len(a) == 2 and a[0] == "dct":
        d, i = dct.get_dct_matrix(int(a[1]))
        result = {"dct": d.tolist(), "idct": i.tolist()}
    elif len(a) == 2 and a[0] == "windows":
        result = protocol.windows(a[1])
    elif len(a) == 2 and a[0] == "make-fixture":
        result = synthetic.make_fixture(a[1])
    elif len(a) == 4 and a[0] == "score":
        result = score(a[1], a[2], int(a[3]))
    else:
        sys.exit("usage: protocol_reference.py randint S:L:H:N ... | dct N | windows DATA_DIR | "
                 "make-fixture DIR | score DATA_DIR h36m|cmu OUTPUT_N")
    emit(result)


def simlpe_main(a):
    if len(a) == 4 and a[0] == "fixtures":
        emit(simlpe.fixtures(a[1], a[2], a[3]))
    elif len(a) in (3, 4) and a[0] == "eval":
        emit(simlpe.evaluate(a[1], a[2], a[3] if len(a) == 4 else "hri256"))
    else:
        sys.exit("usage: simlpe_reference.py fixtures WEIGHTS DATA_DIR OUTDIR | "
                 "eval WEIGHTS DATA_DIR [hri256|ltd8]")


def fk_main(a):
    ap = argparse.ArgumentParser(prog="fk_h36m.py", description="exp-map FK at 25 Hz, root zeroed")
    ap.add_argument("file")
    ap.add_argument("--dataset", choices=["h36m", "cmu"], default="h36m")
    ap.add_argument("--frames", default="0", help="comma-separated frame indices at 25 Hz")
    ap.add_argument("--all", action="store_true", help="every frame at 25 Hz")
    args = ap.parse_args(a)
    try:
        at25 = fk.read_rows(args.file, args.dataset)[0::2]
    except ValueError as e:
        sys.exit(str(e))
    frames = list(range(at25.shape[0])) if args.all else [int(f) for f in args.frames.split(",")]
    for f in frames:
        if not 0 <= f < at25.shape[0]:
            sys.exit(f"frame {f} is outside 0..{at25.shape[0] - 1} (25 Hz)")
    parent, offset = skeletons.skeleton(args.dataset)
    p3d = fk.fkl(at25[frames], parent, offset)
    emit({"dataset": args.dataset, "frames": frames, "frame_count_25hz": int(at25.shape[0]),
          "positions_mm": p3d.tolist()})
