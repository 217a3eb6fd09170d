#!/usr/bin/python3
# Independent numpy reference for mocast's evaluation side: numpy's own RandomState draws,
# LearnTrajDep's test windows (find_indices_srnn / find_indices_256, the CMU per-file draw;
# docs/models.md §7) and its MPJPE (docs/models.md §6.1: the prediction starts as the ground truth,
# used joints are overwritten, twins copied, and the error is averaged over all 32 / 38 joints).
# Written from docs/models.md; shares no code with mocast. FK comes from fk_h36m.py beside this file.
#
#   protocol_reference.py randint SEED:LOW:HIGH:COUNT ...      {"SEED:LOW:HIGH:COUNT": [...]}
#   protocol_reference.py dct N                                LTD's get_dct_matrix: dct, idct
#   protocol_reference.py windows DATA_DIR                     H3.6M S5 and CMU test windows
#   protocol_reference.py make-fixture DIR                     writes a tiny H3.6M + CMU dataset
#   protocol_reference.py score DATA_DIR h36m|cmu OUTPUT_N     MPJPE of zero- and constant-velocity
# Everything prints one JSON object on stdout.
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fk_h36m  # noqa: E402

SEED = 1234567890
H36M_ACTIONS = ["walking", "eating", "smoking", "discussion", "directions", "greeting", "phoning",
                "posing", "purchases", "sitting", "sittingdown", "takingphoto", "waiting",
                "walkingdog", "walkingtogether"]
CMU_ACTIONS = ["basketball", "basketball_signal", "directing_traffic", "jumping", "running",
               "soccer", "walking", "washwindow"]
# docs/models.md §5.1 / §5.2
SETS = {
    "h36m": dict(joints=32, ignored=[0, 1, 6, 11, 16, 20, 23, 24, 28, 31],
                 twins=[(16, 13), (20, 19), (23, 22), (24, 13), (28, 27), (31, 30)]),
    "cmu": dict(joints=38, ignored=[0, 1, 2, 7, 8, 13, 16, 20, 29, 24, 27, 33, 36],
                twins=[(16, 15), (20, 15), (29, 15), (24, 23), (27, 23), (33, 32), (36, 32)]),
}


def randint_table(specs):
    out = {}
    for s in specs:
        seed, low, high, count = (int(v) for v in s.split(":"))
        rng = np.random.RandomState(seed)
        out[s] = [int(rng.randint(low, high)) for _ in range(count)]
    return out


def get_dct_matrix(n):
    """docs/models.md §3: D[k, i] = w_k cos(pi (i + 1/2) k / n); the IDCT is numpy's inverse."""
    dct_m = np.eye(n)
    for k in range(n):
        w = np.sqrt(1 / n) if k == 0 else np.sqrt(2 / n)
        for i in range(n):
            dct_m[k, i] = w * np.cos(np.pi * (i + 1 / 2) * k / n)
    return {"dct": dct_m.tolist(), "idct": np.linalg.inv(dct_m).tolist()}


def frames_25hz(path):
    with open(path) as f:
        rows = sum(1 for line in f if line.strip())
    return len(range(0, rows, 2))


def find_indices(frame_num1, frame_num2, input_n, draws):
    """find_indices_srnn (draws 4) / find_indices_256 (draws 128): the first observed frame of
    each window, subaction 1's windows first."""
    rng = np.random.RandomState(SEED)
    t1, t2 = frame_num1 - 150, frame_num2 - 150
    first, second = [], []
    for _ in range(draws):
        idx1 = rng.randint(16, t1)
        idx2 = rng.randint(16, t2)
        first.append(int(idx1) + 50 - input_n)
        second.append(int(idx2) + 50 - input_n)
    return first + second


def cmu_starts(frames, input_n):
    rng = np.random.RandomState(SEED)
    draws = rng.randint(0, frames - 75, size=8)
    return [int(d) + 50 - input_n for d in draws]


def cmu_test_files(data_dir):
    files = []
    for action in CMU_ACTIONS:
        folder = os.path.join(data_dir, "test", action)
        if not os.path.isdir(folder):
            continue
        ks = sorted(int(n[len(action) + 1:-4]) for n in os.listdir(folder)
                    if n.startswith(action + "_") and n.endswith(".txt") and n[len(action) + 1:-4].isdigit())
        files += [(action, k, os.path.join(folder, "%s_%d.txt" % (action, k))) for k in ks]
    return files


def h36m_test_pairs(data_dir, subject=5):
    pairs = []
    for action in H36M_ACTIONS:
        paths = [os.path.join(data_dir, "S%d" % subject, "%s_%d.txt" % (action, s)) for s in (1, 2)]
        if all(os.path.isfile(p) for p in paths):
            pairs.append((action, paths))
    return pairs


def windows(data_dir):
    """Windows of the real data: H3.6M S5 (ltd8, hri256; input_n 10 and 50) and CMU test."""
    out = {"h36m": [], "cmu": []}
    for action, paths in h36m_test_pairs(os.path.join(data_dir, "h36m")):
        n1, n2 = frames_25hz(paths[0]), frames_25hz(paths[1])
        out["h36m"].append({"action": action, "frames": [n1, n2],
                            "ltd8_in10": find_indices(n1, n2, 10, 4),
                            "hri256_in10": find_indices(n1, n2, 10, 128),
                            "hri256_in50": find_indices(n1, n2, 50, 128)})
    for action, k, path in cmu_test_files(os.path.join(data_dir, "cmu")):
        n = frames_25hz(path)
        out["cmu"].append({"action": action, "file": k, "frames": n, "ltd8_in10": cmu_starts(n, 10)})
    return out


# ---------------------------------------------------------------------------------------------
# A tiny synthetic dataset: smooth, known joint rotations (sinusoids of time, different for every
# exp-map value) and a moving root, which the protocol ignores.


def synthetic_rows(frames, width, phase):
    t = np.arange(frames)[:, None] / 50.0
    c = np.arange(width)[None, :]
    rows = 0.4 * np.sin(2 * np.pi * (0.3 + 0.05 * (c % 7)) * t + phase + 0.7 * c)
    rows[:, 0:3] = np.array([100.0, 0.0, 50.0]) * t  # root translation: zeroed by the loader
    return rows


def make_fixture(root):
    layout = {  # path: (rows, width, phase)
        "h36m/S5/walking_1.txt": (420, 99, 0.0),
        "h36m/S5/walking_2.txt": (380, 99, 1.3),
        "cmu/test/jumping/jumping_1.txt": (300, 117, 0.4),
    }
    for rel, (frames, width, phase) in layout.items():
        path = os.path.join(root, rel)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        np.savetxt(path, synthetic_rows(frames, width, phase), delimiter=",", fmt="%.9g")
    return {"files": sorted(layout)}


# ---------------------------------------------------------------------------------------------
# Scoring


def positions_25hz(path, dataset):
    rows = np.loadtxt(path, delimiter=",", ndmin=2)
    rows[:, 0:6] = 0
    rows = rows.astype(np.float32).astype(np.float64)
    if dataset == "h36m":
        parent, offset = fk_h36m.H36M_PARENT, np.array(fk_h36m.H36M_OFFSET, dtype=np.float64)
    else:
        parent, offset = fk_h36m.CMU_PARENT, 70.0 * np.array(fk_h36m.CMU_OFFSET_RAW, dtype=np.float64)
    return fk_h36m.fkl(rows[0::2], parent, offset)


def window_errors(seq, first, input_n, output_n, dataset, predictor):
    """Per-future-frame MPJPE of one window, LTD's way."""
    s = SETS[dataset]
    used = [j for j in range(s["joints"]) if j not in s["ignored"]]
    observed = seq[first:first + input_n]
    truth = seq[first + input_n:first + input_n + output_n]
    last, before = observed[-1, used], observed[-2, used]
    if predictor == "zero-velocity":
        future_used = np.repeat(last[None], output_n, axis=0)
    else:  # constant velocity: keep moving every coordinate by its last observed step
        steps = np.arange(1, output_n + 1)[:, None, None]
        future_used = last[None] + steps * (last - before)[None]
    pred = truth.copy()
    pred[:, used] = future_used
    for ignored, twin in s["twins"]:
        pred[:, ignored] = pred[:, twin]
    return np.linalg.norm(pred - truth, axis=2).mean(axis=1)  # mean over all joints


def score(data_dir, dataset, output_n, input_n=10):
    horizons = [h for h in (1, 3, 7, 9, 13, 24) if h < output_n]
    per_window = {"zero-velocity": [], "constant-velocity": []}
    actions = []
    if dataset == "h36m":
        for action, paths in h36m_test_pairs(data_dir):
            seqs = [positions_25hz(p, "h36m") for p in paths]
            starts = find_indices(seqs[0].shape[0], seqs[1].shape[0], input_n, 4)
            actions.append(action)
            for k, first in enumerate(starts):
                for name in per_window:
                    e = window_errors(seqs[0 if k < 4 else 1], first, input_n, output_n, "h36m", name)
                    per_window[name].append((action, e))
    else:
        for action, _, path in cmu_test_files(data_dir):
            seq = positions_25hz(path, "cmu")
            if action not in actions:
                actions.append(action)
            for first in cmu_starts(seq.shape[0], input_n):
                for name in per_window:
                    per_window[name].append((action, window_errors(seq, first, input_n, output_n, "cmu", name)))
    out = {"actions": actions, "horizons": horizons}
    for name, rows in per_window.items():
        table = {}
        for action in actions:
            e = np.mean([r for a, r in rows if a == action], axis=0)
            table[action] = [float(e[h]) for h in horizons]
        table["average"] = [float(np.mean([table[a][i] for a in actions])) for i in range(len(horizons))]
        out[name] = {"per_action": table, "per_window": [r.tolist() for _, r in rows]}
    return out


def main():
    a = sys.argv[1:]
    if len(a) >= 2 and a[0] == "randint":
        result = randint_table(a[1:])
    elif len(a) == 2 and a[0] == "dct":
        result = get_dct_matrix(int(a[1]))
    elif len(a) == 2 and a[0] == "windows":
        result = windows(a[1])
    elif len(a) == 2 and a[0] == "make-fixture":
        result = make_fixture(a[1])
    elif len(a) == 4 and a[0] == "score":
        result = score(a[1], a[2], int(a[3]))
    else:
        sys.exit("usage: protocol_reference.py randint S:L:H:N ... | dct N | windows DATA_DIR | "
                 "make-fixture DIR | score DATA_DIR h36m|cmu OUTPUT_N")
    json.dump(result, sys.stdout)
    sys.stdout.write("\n")


if __name__ == "__main__":
    main()
