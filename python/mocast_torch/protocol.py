"""LearnTrajDep's test windows, drawn exactly as numpy draws them: H3.6M's find_indices_srnn
(ltd8, 4 draws per sub-action) and find_indices_256 (hri256, 128 draws), and CMU's 8 draws per
test file, each from a fresh RandomState(1234567890).

A test set is the list of windows with the positions of their clips; actions whose files are
missing are named, not scored (the shared H3.6M S5 lacks some).
"""
import os

import numpy as np

from . import fk

SEED = 1234567890
H36M_ACTIONS = ["walking", "eating", "smoking", "discussion", "directions", "greeting", "phoning",
                "posing", "purchases", "sitting", "sittingdown", "takingphoto", "waiting",
                "walkingdog", "walkingtogether"]
CMU_ACTIONS = ["basketball", "basketball_signal", "directing_traffic", "jumping", "running",
               "soccer", "walking", "washwindow"]


def randint_table(specs):
    out = {}
    for s in specs:
        seed, low, high, count = (int(v) for v in s.split(":"))
        rng = np.random.RandomState(seed)
        out[s] = [int(rng.randint(low, high)) for _ in range(count)]
    return out


def frames_25hz(path, step=2):
    """Frames of every step-th row (LTD keeps every second: "25 Hz")."""
    with open(path) as f:
        rows = sum(1 for line in f if line.strip())
    return len(range(0, rows, step))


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


def cmu_starts_at_step(frames_ltd, frames, step, input_n, output_n=25):
    """At another frame step than LTD's 2, each window predicts from the moment of the file LTD's
    draw predicts from, on the nearest frame, kept inside the file; None if no window fits."""
    if frames < input_n + output_n:
        return None
    out = []
    for start in cmu_starts(frames_ltd, 0):
        at = round(start * 2 / step)
        out.append(min(max(at, input_n), frames - output_n) - input_n)
    return out


def numbered_files(folder, action):
    """{action}_{k}.txt in folder by k (CMU's numbering has gaps: directing_traffic_1, _4)."""
    if not os.path.isdir(folder):
        return []
    stems = [n[len(action) + 1:-4] for n in os.listdir(folder)
             if n.startswith(action + "_") and n.endswith(".txt")]
    ks = sorted(int(s) for s in stems if s.isdigit())
    return [(k, os.path.join(folder, "%s_%d.txt" % (action, k))) for k in ks]


def cmu_test_files(data_dir):
    """data_dir: the CMU folder (train/, test/)."""
    files = []
    for action in CMU_ACTIONS:
        files += [(action, k, p) for k, p in numbered_files(os.path.join(data_dir, "test", action), action)]
    return files


def h36m_test_pairs(data_dir, subject=5):
    """data_dir: the H3.6M folder (S1/, S5/, ...); the actions with both sub-actions."""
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
        n, n24 = frames_25hz(path), frames_25hz(path, 5)
        out["cmu"].append({"action": action, "file": k, "frames": n, "ltd8_in10": cmu_starts(n, 10),
                           "frames_step5": n24, "step5_in10": cmu_starts_at_step(n, n24, 5, 10)})
    return out


def dataset_of_folder(data_dir):
    """What mocast eval --data takes: an H3.6M folder (S1/ or S5/) or a CMU one (test/)."""
    if os.path.isdir(os.path.join(data_dir, "S5")) or os.path.isdir(os.path.join(data_dir, "S1")):
        return "h36m"
    if os.path.isdir(os.path.join(data_dir, "test")):
        return "cmu"
    raise ValueError(f"{data_dir}: not an H3.6M (S1/, S5/ ...) or CMU (train/, test/) data folder")


class TestSet:
    """windows: (action, subaction or file number, path, first observed frame, sequence index);
    sequences: positions [frames, joints, 3] of each clip; actions: those scored, in LTD's order."""

    def __init__(self, dataset, data_dir, input_n, subject=5, draws=4):
        self.dataset, self.windows, self.sequences = dataset, [], []
        self.actions, self.incomplete, self.missing_files = [], [], []
        if dataset == "h36m":
            for action in H36M_ACTIONS:
                paths = [os.path.join(data_dir, "S%d" % subject, "%s_%d.txt" % (action, s)) for s in (1, 2)]
                missing = [p for p in paths if not os.path.isfile(p)]
                self.missing_files += missing
                if missing:
                    self.incomplete.append(action)
                    continue
                self.actions.append(action)
                seqs = [fk.positions_25hz(p, "h36m") for p in paths]
                base = len(self.sequences)
                self.sequences += seqs
                starts = find_indices(seqs[0].shape[0], seqs[1].shape[0], input_n, draws)
                for k, first in enumerate(starts):
                    sub = 0 if k < draws else 1
                    self.windows.append((action, sub + 1, paths[sub], first, base + sub))
        else:
            for action in CMU_ACTIONS:
                folder = os.path.join(data_dir, "test", action)
                if not os.path.isdir(folder):
                    self.missing_files.append(folder)
                files = numbered_files(folder, action)
                (self.actions if files else self.incomplete).append(action)
                for k, path in files:
                    seq = fk.positions_25hz(path, "cmu")
                    self.sequences.append(seq)
                    for first in cmu_starts(seq.shape[0], input_n):
                        self.windows.append((action, k, path, first, len(self.sequences) - 1))
