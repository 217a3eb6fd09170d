"""Scoring forecasts LearnTrajDep's way: the prediction starts as the ground truth, the used
joints are overwritten, twins are copied, and MPJPE is the mean over all 32 / 38 skeleton joints,
per future frame, averaged per action and then over the actions (as mocast's
src/model/evaluate.cpp reports it, so the two tables line up row for row).
"""
import numpy as np
import torch

from . import joint_sets
from .dct import Window


def horizon_frames(output_n):
    return [h for h in (1, 3, 7, 9, 13, 24) if h < output_n]


def horizon_ms(output_n):
    return [(f + 1) * 40 for f in horizon_frames(output_n)]


def baseline_future(observed_used, output_n, predictor):
    """zero-velocity repeats the last observed frame; constant-velocity keeps moving every
    coordinate by its last observed step. observed_used: [input_n, used, 3]."""
    last, before = observed_used[-1], observed_used[-2]
    if predictor == "zero-velocity":
        return np.repeat(last[None], output_n, axis=0)
    steps = np.arange(1, output_n + 1)[:, None, None]
    return last[None] + steps * (last - before)[None]


def window_errors(seq, first, input_n, output_n, dataset, future_used):
    """Per-future-frame MPJPE of one window; future_used [output_n, used, 3]."""
    truth = seq[first + input_n:first + input_n + output_n]
    pred = joint_sets.fill_prediction(truth, future_used, dataset)
    return np.linalg.norm(pred - truth, axis=2).mean(axis=1)  # mean over all joints


def gcn_forecasts(model, meta, test_set, device="cpu", batch=128):
    """The model's future used joints [windows, output_n, used, 3] for every test window."""
    dataset = test_set.dataset
    used = joint_sets.used_joints(dataset)
    inn, outn = meta["input_n"], meta["output_n"]
    window = Window(inn, outn, meta["dct_n"], device)
    out = []
    for s in range(0, len(test_set.windows), batch):
        chunk = test_set.windows[s:s + batch]
        observed = np.stack([test_set.sequences[w[4]][w[3]:w[3] + inn][:, used].reshape(inn, -1)
                             for w in chunk])
        x = torch.from_numpy(observed).float().to(device)
        with torch.no_grad():
            traj = window.trajectories(model(window.coefficients(x)))
        out.append(traj[:, inn:].double().cpu().numpy().reshape(len(chunk), outn, len(used), 3))
    return np.concatenate(out) if out else np.zeros((0, outn, len(used), 3))


def per_window_errors(test_set, input_n, output_n, forecasts):
    return [window_errors(test_set.sequences[w[4]], w[3], input_n, output_n, test_set.dataset, f)
            for w, f in zip(test_set.windows, forecasts)]


def table(name, test_set, output_n, errors, protocol="ltd8"):
    """mocast's eval table (meta.json "evaluation"): a row per action and the average."""
    frames = horizon_frames(output_n)
    rows = []
    for action in test_set.actions:
        e = [errors[i] for i, w in enumerate(test_set.windows) if w[0] == action]
        mean = np.mean(e, axis=0)
        rows.append({"model": name, "action": action, "mpjpe_mm": [float(mean[h]) for h in frames],
                     "windows": len(e)})
    average = [float(np.mean([r["mpjpe_mm"][i] for r in rows])) for i in range(len(frames))] \
        if rows else [None] * len(frames)
    rows.append({"model": name, "action": "average", "mpjpe_mm": average,
                 "windows": len(test_set.windows)})
    return {"protocol": protocol, "horizons_ms": horizon_ms(output_n), "rows": rows,
            "incomplete_actions": test_set.incomplete}


def evaluate_model(model, meta, test_set, device="cpu"):
    was_training = model.training
    model.eval()
    forecasts = gcn_forecasts(model, meta, test_set, device)
    model.train(was_training)
    errors = per_window_errors(test_set, meta["input_n"], meta["output_n"], forecasts)
    return table(meta["name"], test_set, meta["output_n"], errors)
