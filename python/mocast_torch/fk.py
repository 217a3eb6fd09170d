"""Exp-map forward kinematics, as LearnTrajDep's `fkl_torch` + `expmap2rotmat_torch`, in numpy.

`positions_25hz` is how every clip enters the models: the text file's rows, root translation
and rotation zeroed, rounded to float32 as LearnTrajDep's loader does, every second row (25 Hz),
then FK in float64. Positions are [frames, joints, 3] in mm.
"""
import numpy as np

from . import skeletons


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


def read_rows(path, dataset):
    """The file's rows with columns 0-5 zeroed (LTD's loader) and its float32 rounding."""
    rows = np.loadtxt(path, delimiter=",", ndmin=2)
    if rows.shape[1] != skeletons.ROW_WIDTH[dataset]:
        raise ValueError(f"{path}: rows have {rows.shape[1]} values, expected "
                         f"{skeletons.ROW_WIDTH[dataset]} ({dataset})")
    rows[:, 0:6] = 0
    return rows.astype(np.float32).astype(np.float64)


def positions_25hz(path, dataset):
    parent, offset = skeletons.skeleton(dataset)
    return fkl(read_rows(path, dataset)[0::2], parent, offset)
