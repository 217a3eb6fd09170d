"""LearnTrajDep's DCT over a window: the observed frames padded with the last one (or carried on at
constant or damped velocity, docs/models.md §3.2), the first dct_n coefficients of every node's
trajectory in, all seq_len frames back out.

Tensors are batch-major: trajectories [B, T, N], coefficients [B, N, dct_n] (the models' layout).
"""
import numpy as np
import torch


def get_dct_matrix(n):
    """LTD's get_dct_matrix: D[k, i] = w_k cos(pi (i + 1/2) k / n); the IDCT is numpy's inverse."""
    dct_m = np.eye(n)
    for k in range(n):
        w = np.sqrt(1 / n) if k == 0 else np.sqrt(2 / n)
        for i in range(n):
            dct_m[k, i] = w * np.cos(np.pi * (i + 1 / 2) * k / n)
    return dct_m, np.linalg.inv(dct_m)


def pad_indices(input_n, output_n):
    return list(range(input_n)) + [input_n - 1] * output_n


def padded(observed, output_n, padding="last-frame"):
    """observed [B, input_n, N] extended over the horizon (docs/models.md §3.2): the last frame
    held, with "constant-velocity" the last observed step carried on, or with "damped-velocity"
    carried on halving at every frame (k steps out: 1 + 1/2 + ... + 1/2^(k-1) steps)."""
    last = observed[:, -1:]
    steps = torch.arange(1, output_n + 1, dtype=observed.dtype).view(1, -1, 1)
    if padding == "constant-velocity":
        extension = last + steps * (last - observed[:, -2:-1])
    elif padding == "damped-velocity":
        extension = last + 2.0 * (1.0 - 0.5 ** steps) * (last - observed[:, -2:-1])
    elif padding == "last-frame":
        extension = last.expand(-1, output_n, -1)
    else:
        raise ValueError("unknown padding " + repr(padding))
    return torch.cat([observed, extension], dim=1)


def to_dct(padded, dct_n):
    """padded [B, T, N] → [B, N, dct_n]."""
    dct_m, _ = get_dct_matrix(padded.shape[1])
    d = torch.from_numpy(dct_m[:dct_n]).float()
    return torch.matmul(d, padded).transpose(1, 2)


def from_dct(coeffs, seq_len):
    """[B, N, dct_n] → trajectories [B, T, N]."""
    _, idct_m = get_dct_matrix(seq_len)
    i = torch.from_numpy(idct_m[:, :coeffs.shape[2]]).float()
    return torch.matmul(i, coeffs.transpose(1, 2))


class Window:
    """The DCT of one window shape, its matrices made once (training calls it every step)."""

    def __init__(self, input_n, output_n, dct_n, device=None):
        self.input_n, self.output_n, self.seq_len = input_n, output_n, input_n + output_n
        dct_m, idct_m = get_dct_matrix(self.seq_len)
        self.dct = torch.from_numpy(dct_m[:dct_n]).float().to(device)
        self.idct = torch.from_numpy(idct_m[:, :dct_n]).float().to(device)
        self.pad = torch.tensor(pad_indices(input_n, output_n), device=device)

    def coefficients(self, observed):
        """observed [B, input_n, N] → the padded window's [B, N, dct_n]."""
        return torch.matmul(self.dct, observed.index_select(1, self.pad)).transpose(1, 2)

    def trajectories(self, coeffs):
        """[B, N, dct_n] → [B, seq_len, N]."""
        return torch.matmul(self.idct, coeffs.transpose(1, 2))


def ltd_loss(traj, truth):
    """LTD's mpjpe_error_p3d: mean over batch × frames × joints of the L2 distance."""
    b, t, n = traj.shape
    return torch.norm((traj - truth).reshape(b, t, n // 3, 3), dim=3).mean()
