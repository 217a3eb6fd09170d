#!/usr/bin/python3
# Independent reference for mocast's exp-map forward kinematics: a numpy re-implementation of
# LearnTrajDep's `fkl_torch` + `expmap2rotmat_torch` (docs/data.md §5), with the H3.6M and CMU
# skeleton tables typed in from docs/data.md §5.4 and §5.5. Shares no code with mocast.
#
#   fk_h36m.py FILE [--dataset h36m|cmu] [--frames 0,1,10] [--all]
#
# Reads FILE (comma-separated rows), zeroes columns 0-5 as LTD's loader does, keeps every second
# row (25 Hz) and prints {"dataset", "frames", "frame_count_25hz", "positions_mm"} as JSON, where
# frames are indices at 25 Hz and positions_mm is [frame][joint][3] in the table's units (mm).
import argparse
import json
import sys

import numpy as np

H36M_PARENT = [-1, 0, 1, 2, 3, 4, 0, 6, 7, 8, 9, 0, 11, 12, 13, 14, 12, 16, 17, 18, 19, 20, 19,
               22, 12, 24, 25, 26, 27, 28, 27, 30]
H36M_OFFSET = [
    (0, 0, 0), (-132.948591, 0, 0), (0, -442.894612, 0), (0, -454.206447, 0),
    (0, 0, 162.767078), (0, 0, 74.999437), (132.948826, 0, 0), (0, -442.894413, 0),
    (0, -454.206590, 0), (0, 0, 162.767426), (0, 0, 74.999948), (0, 0.100000, 0),
    (0, 233.383263, 0), (0, 257.077681, 0), (0, 121.134938, 0), (0, 115.002227, 0),
    (0, 257.077681, 0), (0, 151.034226, 0), (0, 278.882773, 0), (0, 251.733451, 0),
    (0, 0, 0), (0, 0, 99.999627), (0, 100.000188, 0), (0, 0, 0),
    (0, 257.077681, 0), (0, 151.031437, 0), (0, 278.892924, 0), (0, 251.728680, 0),
    (0, 0, 0), (0, 0, 99.999888), (0, 137.499922, 0), (0, 0, 0),
]

CMU_PARENT = [-1, 0, 1, 2, 3, 4, 5, 0, 7, 8, 9, 10, 11, 0, 13, 14, 15, 16, 17, 18, 15, 20, 21, 22,
              23, 24, 25, 23, 27, 15, 29, 30, 31, 32, 33, 34, 32, 36]
CMU_OFFSET_RAW = [
    (0, 0, 0), (0, 0, 0), (1.65674, -1.80282, 0.62477), (2.59720, -7.13576, 0),
    (2.49236, -6.84770, 0), (0.19704, -0.54136, 2.14581), (0, 0, 1.11249), (0, 0, 0),
    (-1.61070, -1.80282, 0.62476), (-2.59502, -7.12977, 0), (-2.46780, -6.78024, 0),
    (-0.23024, -0.63258, 2.13368), (0, 0, 1.11569), (0, 0, 0), (0.01961, 2.05450, -0.14112),
    (0.01021, 2.06436, -0.05921), (0, 0, 0), (0.00713, 1.56711, 0.14968),
    (0.03429, 1.56041, -0.10006), (0.01305, 1.62560, -0.05265), (0, 0, 0),
    (3.54205, 0.90436, -0.17364), (4.86513, 0, 0), (3.35554, 0, 0), (0, 0, 0), (0.66117, 0, 0),
    (0.53306, 0, 0), (0, 0, 0), (0.54120, 0, 0.54120), (0, 0, 0), (-3.49802, 0.75994, -0.32616),
    (-5.02649, 0, 0), (-3.36431, 0, 0), (0, 0, 0), (-0.73041, 0, 0), (-0.58887, 0, 0), (0, 0, 0),
    (-0.59786, 0, 0.59786),
]


def expmap2rotmat(r):
    """Rodrigues as in LTD's expmap2rotmat_torch: eps 1e-7, R for row vectors. r: [n, 3]."""
    theta = np.linalg.norm(r, axis=1)
    r0 = r / (theta[:, None] + 1e-7)
    n = r.shape[0]
    k = np.zeros((n, 3, 3))
    k[:, 0, 1] = -r0[:, 2]
    k[:, 0, 2] = r0[:, 1]
    k[:, 1, 2] = -r0[:, 0]
    k = k - np.transpose(k, (0, 2, 1))
    s = np.sin(theta)[:, None, None]
    c = np.cos(theta)[:, None, None]
    return np.eye(3)[None] + s * k + (1 - c) * np.matmul(k, k)


def fkl(angles, parent, offset):
    """LTD's fkl_torch: angles [n, 3 + 3J]; joints whose parent is the root are never updated."""
    n = angles.shape[0]
    j_n = offset.shape[0]
    p3d = np.repeat(offset[None], n, axis=0).copy()
    rot = expmap2rotmat(angles[:, 3:].reshape(-1, 3)).reshape(n, j_n, 3, 3)
    for i in range(1, j_n):
        if parent[i] > 0:
            rot[:, i] = np.matmul(rot[:, i], rot[:, parent[i]])
            p3d[:, i] = np.matmul(offset[i][None, None, :], rot[:, parent[i]])[:, 0] + p3d[:, parent[i]]
    return p3d


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("file")
    ap.add_argument("--dataset", choices=["h36m", "cmu"], default="h36m")
    ap.add_argument("--frames", default="0", help="comma-separated frame indices at 25 Hz")
    ap.add_argument("--all", action="store_true", help="every frame at 25 Hz")
    a = ap.parse_args()

    rows = np.loadtxt(a.file, delimiter=",", ndmin=2)
    if a.dataset == "h36m":
        parent, offset, width = H36M_PARENT, np.array(H36M_OFFSET, dtype=np.float64), 99
    else:
        parent, offset, width = CMU_PARENT, 70.0 * np.array(CMU_OFFSET_RAW, dtype=np.float64), 117
    if rows.shape[1] != width:
        sys.exit(f"{a.file}: rows have {rows.shape[1]} values, expected {width}")
    rows[:, 0:6] = 0  # LTD's loader zeroes the global translation and rotation
    # LTD converts the loaded rows to float32 before FK; do the same, then compute in float64.
    rows = rows.astype(np.float32).astype(np.float64)
    at25 = rows[0::2]
    frames = list(range(at25.shape[0])) if a.all else [int(f) for f in a.frames.split(",")]
    for f in frames:
        if not 0 <= f < at25.shape[0]:
            sys.exit(f"frame {f} is outside 0..{at25.shape[0] - 1} (25 Hz)")
    p3d = fkl(at25[frames], parent, offset)
    json.dump({"dataset": a.dataset, "frames": frames, "frame_count_25hz": int(at25.shape[0]),
               "positions_mm": p3d.tolist()}, sys.stdout)
    sys.stdout.write("\n")


if __name__ == "__main__":
    main()
