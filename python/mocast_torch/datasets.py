"""Training and validation windows of a config, as mocast's trainer makes them
(src/model/trainer.cpp): every start of every training file at 25 Hz, stride 1; validation from
the named subjects' files, or else from the last holdout_fraction of each training file (CMU
only when the config names holdout_fraction, as LearnTrajDep's CMU schedule validates nothing).

All sequences live in one float32 array of nodes [frames, N]; a window is the row of its first
frame in that array, so a batch is one gather (on the GPU too).
"""
import os

import numpy as np

from . import fk, joint_sets, protocol


def list_h36m(data_dir, subjects):
    return [os.path.join(data_dir, "S%d" % s, "%s_%d.txt" % (a, sub))
            for s in subjects for a in protocol.H36M_ACTIONS for sub in (1, 2)
            if os.path.isfile(os.path.join(data_dir, "S%d" % s, "%s_%d.txt" % (a, sub)))]


def list_cmu(data_dir, split):
    return [p for a in protocol.CMU_ACTIONS
            for _, p in protocol.numbered_files(os.path.join(data_dir, split, a), a)]


class TrainData:
    """nodes [rows, N] float32; train / validation: int64 arrays of first rows; files: the
    training files then the validation ones; window_names(ids): "file:start" labels."""

    def __init__(self, c):
        dataset, seq_len = c["dataset"], c["input_n"] + c["output_n"]
        self.notes = []
        if dataset == "h36m":
            train_files, validation_files = [], []
            for s in c["train_subjects"]:
                found = list_h36m(c["data_dir"], [s])
                if not found:
                    self.notes.append("S%d is not in the data folder" % s)
                train_files += found
            for s in c["validation_subjects"]:
                found = list_h36m(c["data_dir"], [s])
                if not found:
                    self.notes.append("validation subject S%d is not in the data folder" % s)
                validation_files += found
        else:
            train_files, validation_files = list_cmu(c["data_dir"], "train"), []
        if not train_files:
            raise ValueError(f"{c['data_dir']}:0:0: error: no training files found\nhint: data_dir must "
                             + ("hold S1/, S6/, ... with <action>_<n>.txt" if dataset == "h36m"
                                else "hold train/<action>/<action>_<n>.txt"))
        holdout = ((dataset != "cmu" or c["holdout_named"]) and not validation_files
                   and c["holdout_fraction"] > 0)
        self.files = train_files + ([] if holdout else validation_files)
        self.train_files = len(train_files)
        self.validation_files = len(train_files) if holdout else len(validation_files)
        parts, starts, frames = [], [], []
        row = 0
        for path in self.files:
            nodes = joint_sets.used_nodes(fk.positions_25hz(path, dataset), dataset)
            parts.append(nodes.astype(np.float32))
            starts.append(row)
            frames.append(nodes.shape[0])
            row += nodes.shape[0]
        if c["mirror"]:  # each training file once more, mirrored (docs/models.md §4.1)
            for i in range(self.train_files):
                parts.append(joint_sets.mirror(parts[i], dataset))
                starts.append(row)
                frames.append(frames[i])
                row += frames[i]
        self.nodes = np.concatenate(parts)
        self.file_rows = starts
        mirrored = len(self.files)  # parts from here on are mirrored training files
        train, validation = [], []
        stride = c["validation_stride"]
        for i, (first, n) in enumerate(zip(starts, frames)):
            if i < self.train_files or i >= mirrored:
                cut = int(n * (1.0 - c["holdout_fraction"])) if holdout else n
                train += [first + s for s in range(0, cut - seq_len + 1)]
                if holdout and i < mirrored:
                    validation += [first + s for s in range(cut, n - seq_len + 1, stride)]
            else:
                validation += [first + s for s in range(0, n - seq_len + 1, stride)]
        self.train = np.array(train, dtype=np.int64)
        self.validation = np.array(validation, dtype=np.int64)
        if holdout:
            self.validation_kind = "the last %.0f%% of each training file" % (c["holdout_fraction"] * 100)
        elif validation_files:
            self.validation_kind = "subjects" + "".join(" S%d" % s for s in c["validation_subjects"])
        else:
            self.validation_kind = "none (the test protocol is reported instead)"

    def window_names(self, rows):
        """"path:start" of windows given by their first rows (start at 25 Hz within the file)."""
        which = np.searchsorted(self.file_rows, rows, side="right") - 1
        n = len(self.files)  # parts from n on are mirrored training files
        return ["%s%s:%d" % (self.files[f % n], " (mirrored)" if f >= n else "", r - self.file_rows[f])
                for f, r in zip(which, rows)]
