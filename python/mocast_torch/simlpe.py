"""siMLPe (Guo et al., WACV 2023) in plain PyTorch, written from docs/models.md §12: the model as
a torch.nn.Module with its authors' state_dict names, the rolling to 25 frames, and the authors'
evaluation (hri256 with 50 observed frames, MPJPE over all 32 joints). It is the independent
reference that mocast's C++ siMLPe is tested against; it never calls mocast.

Conventions: positions in metres on the 22 used joints of h36m-22, joint-major (x, y, z of one
joint, then the next), windows [B, 50, 66]; the network returns [B, 10, 66].
"""
import collections

import numpy as np
import torch
from torch import nn

from . import dct, joint_sets, protocol, scoring

INPUT_N, STEP_N, OUTPUT_N, FEATURES, BLOCKS = 50, 10, 25, 66, 48
# The released file's block names (an older version of the authors' code) and today's.
OLD_PREFIX, NEW_PREFIX = "motion_transformer.transformer.", "motion_mlp.mlps."


class FeatureNorm(nn.Module):
    """Layer norm over the 66 features of each time column of [B, 66, 50]: mean and biased
    variance over the features, eps 1e-5 inside the square root, per-feature alpha and beta."""

    def __init__(self, features):
        super().__init__()
        self.alpha = nn.Parameter(torch.ones(1, features, 1))
        self.beta = nn.Parameter(torch.zeros(1, features, 1))

    def forward(self, x):
        mean = x.mean(dim=1, keepdim=True)
        var = ((x - mean) ** 2).mean(dim=1, keepdim=True)
        return (x - mean) / torch.sqrt(var + 1e-5) * self.alpha + self.beta


class TemporalFc(nn.Module):
    """A Linear 50 → 50 along time, applied to each of the 66 feature rows."""

    def __init__(self, frames):
        super().__init__()
        self.fc = nn.Linear(frames, frames)

    def forward(self, x):
        return self.fc(x)


class Block(nn.Module):
    def __init__(self, frames, features):
        super().__init__()
        self.fc0 = TemporalFc(frames)
        self.norm0 = FeatureNorm(features)

    def forward(self, x):
        return x + self.norm0(self.fc0(x))


class BlockStack(nn.Module):
    def __init__(self, frames, features, blocks):
        super().__init__()
        self.mlps = nn.ModuleList([Block(frames, features) for _ in range(blocks)])

    def forward(self, x):
        for block in self.mlps:
            x = block(x)
        return x


class SiMLPe(nn.Module):
    """DCT over the 50 frames → motion_fc_in → 48 blocks (features × time) → motion_fc_out →
    IDCT, first 10 frames → + the last observed frame. No activation anywhere."""

    def __init__(self, input_n=INPUT_N, features=FEATURES, blocks=BLOCKS, step_n=STEP_N):
        super().__init__()
        self.input_n, self.step_n = input_n, step_n
        self.motion_fc_in = nn.Linear(features, features)
        self.motion_mlp = BlockStack(input_n, features, blocks)
        self.motion_fc_out = nn.Linear(features, features)
        d, i = dct.get_dct_matrix(input_n)
        self.register_buffer("dct_m", torch.from_numpy(d).float(), persistent=False)
        self.register_buffer("idct_m", torch.from_numpy(i).float(), persistent=False)

    def forward(self, x):
        z = torch.matmul(self.dct_m, x)                   # [B, 50, 66]
        f = self.motion_fc_in(z).transpose(1, 2)          # [B, 66, 50]
        f = self.motion_mlp(f)
        y = self.motion_fc_out(f.transpose(1, 2))         # [B, 50, 66]
        out = torch.matmul(self.idct_m, y)[:, :self.step_n]
        return out + x[:, -1:, :]


def canonical_state_dict(state):
    """Both spellings of the block names → today's (motion_mlp.mlps.N.…)."""
    out = collections.OrderedDict()
    for k, v in state.items():
        name = NEW_PREFIX + k[len(OLD_PREFIX):] if k.startswith(OLD_PREFIX) else k
        if name in out:
            raise ValueError(f"{k}: the tensor appears under both spellings")
        out[name] = v
    return out


def load(path):
    """The model in eval mode from a torch.save'd state dict (the authors' .pth or mocast's
    weights.pt), loaded strictly as float32."""
    state = torch.load(path, map_location="cpu")
    if isinstance(state, dict) and "state_dict" in state:
        state = state["state_dict"]
    model = SiMLPe()
    model.load_state_dict({k: v.float() for k, v in canonical_state_dict(state).items()}, strict=True)
    return model.eval()


def step(model, observed_mm):
    """One network call: [B, 50, 66] mm → the next 10 frames [B, 10, 66] mm."""
    with torch.no_grad():
        return model(observed_mm / 1000.0) * 1000.0


def rolled(model, observed_mm, output_n=OUTPUT_N):
    """docs/models.md §12.3: predict 10, drop the window's first 10 frames and append the 10
    predicted (in metres), repeat until output_n frames are there; [B, output_n, 66] mm."""
    window = observed_mm / 1000.0
    pieces, have = [], 0
    with torch.no_grad():
        while have < output_n:
            out = model(window)
            pieces.append(out)
            have += out.shape[1]
            window = torch.cat([window[:, out.shape[1]:], out], dim=1)
    return torch.cat(pieces, dim=1)[:, :output_n] * 1000.0


def forecasts(model, test_set, input_n=INPUT_N, output_n=OUTPUT_N, batch=256):
    """The rolled future of every test window's used joints, [windows, output_n, 22, 3] mm."""
    used = joint_sets.used_joints("h36m")
    out = []
    for s in range(0, len(test_set.windows), batch):
        chunk = test_set.windows[s:s + batch]
        observed = np.stack([test_set.sequences[w[4]][w[3]:w[3] + input_n][:, used].reshape(input_n, -1)
                             for w in chunk])
        future = rolled(model, torch.from_numpy(observed).float(), output_n)
        out.append(future.double().numpy().reshape(len(chunk), output_n, len(used), 3))
    return np.concatenate(out)


def evaluate(weights, data_dir, protocol_name="hri256"):
    """The authors' evaluation on S5 of data_dir (input_n 50, 25 frames rolled): per action, the
    mean over its windows at mocast's report horizons, and the average over the actions."""
    model = load(weights)
    draws = {"hri256": 128, "ltd8": 4}[protocol_name]
    test_set = protocol.TestSet("h36m", data_dir, INPUT_N, draws=draws)
    future = forecasts(model, test_set)
    errors = scoring.per_window_errors(test_set, INPUT_N, OUTPUT_N, future)
    result = scoring.table("simlpe", test_set, OUTPUT_N, errors, protocol_name)
    result["windows"] = len(test_set.windows)
    return result


def fixtures(weights, data_dir, out_dir):
    """What mocast's C++ siMLPe tests compare with: real S5 windows (the first window of each
    sub-action of each complete action, hri256 with 50 observed frames) with one network call and
    the rolled 25 frames from these weights, and weights files good and bad for the importer."""
    import os
    os.makedirs(out_dir, exist_ok=True)
    model = load(weights)
    test_set = protocol.TestSet("h36m", data_dir, INPUT_N, draws=128)
    used = joint_sets.used_joints("h36m")
    picked = [w for k, w in enumerate(test_set.windows) if k % 128 == 0]
    observed = torch.from_numpy(np.stack([
        test_set.sequences[w[4]][w[3]:w[3] + INPUT_N][:, used].reshape(INPUT_N, -1)
        for w in picked])).float()
    torch.save({"observed_mm": observed, "step_mm": step(model, observed),
                "rolled_mm": rolled(model, observed)}, os.path.join(out_dir, "windows.pt"))
    released = torch.load(weights, map_location="cpu")
    torch.save(canonical_state_dict(released), os.path.join(out_dir, "new_spelling.pt"))
    torch.save(SiMLPe(input_n=40).state_dict(), os.path.join(out_dir, "wrong_frames.pt"))
    torch.save(SiMLPe(blocks=47).state_dict(), os.path.join(out_dir, "fewer_blocks.pt"))
    both = collections.OrderedDict(released)
    both[NEW_PREFIX + "0.fc0.fc.weight"] = released[OLD_PREFIX + "0.fc0.fc.weight"]
    torch.save(both, os.path.join(out_dir, "both_spellings.pt"))
    with open(weights, "rb") as f:
        data = f.read()
    with open(os.path.join(out_dir, "truncated.pth"), "wb") as f:
        f.write(data[:len(data) * 3 // 5])
    return {"windows": len(picked), "files": sorted(os.listdir(out_dir))}
