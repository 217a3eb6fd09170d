"""A tiny synthetic dataset in the H3.6M and CMU text layouts, for mocast's evaluation tests:
smooth, known joint rotations (sinusoids of time, different for every exp-map value) and a
moving root, which the loaders zero.
"""
import os

import numpy as np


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
