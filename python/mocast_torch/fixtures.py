"""Fixtures for mocast's C++ model tests (tests/model): the two GCNs with random but realistic
weights on real windows, their outputs, training-mode gradients and BatchNorm updates, and
weights files in every form people have, good and bad (for `mocast import-pytorch`).

  OUTDIR/counts.json                    learnable parameter counts of many configurations
  OUTDIR/cases/<case>/spec.json         the model, as mocast's ModelSpec fields
  OUTDIR/cases/<case>/state_dict.pt     torch.save(dict(model.state_dict()))
  OUTDIR/cases/<case>/expected.pt       dict of tensors: inputs, eval/train outputs, grads
  OUTDIR/checkpoints/*                  files for import-pytorch, good and bad (see below)
"""
import copy
import json
import os

import numpy as np
import torch
from torch import nn

from . import fk, joint_sets
from .checkpoint import load_model
from .dct import from_dct, ltd_loss, pad_indices, to_dct
from .models import build, learnable_count


def real_windows(data_dir, dataset, seq_len, batch, seed):
    if dataset == "h36m":
        path = os.path.join(data_dir, "h36m", "S5", "walking_1.txt")
    else:
        path = os.path.join(data_dir, "cmu", "test", "basketball", "basketball_1.txt")
    nodes = joint_sets.used_nodes(fk.positions_25hz(path, dataset), dataset)
    rng = np.random.RandomState(seed)
    starts = rng.randint(0, nodes.shape[0] - seq_len, size=batch)
    return torch.from_numpy(np.stack([nodes[s:s + seq_len] for s in starts])).float()


def bn_modules(model):
    return [m for m in model.modules() if isinstance(m, nn.BatchNorm1d)]


def set_dropout(model, p):
    for m in model.modules():
        if isinstance(m, nn.Dropout):
            m.p = p


def randomise(model, calibration_input, seed):
    """Random but realistic weights: BN running statistics measured on real windows (so that
    tanh does not saturate and the BN path is really exercised), then perturbed, and random
    BN affine parameters."""
    g = torch.Generator().manual_seed(seed)
    with torch.no_grad():
        for bn in bn_modules(model):
            bn.reset_running_stats()
            bn.momentum = None  # cumulative average: the stats of the calibration batch
        calibration = copy.deepcopy(model)  # the same tensors' values, without dropout
        set_dropout(calibration, 0.0)
        calibration.train()
        calibration(calibration_input)
        model.load_state_dict(calibration.state_dict())
        for bn in bn_modules(model):
            bn.momentum = 0.1
            c = bn.num_features
            std = bn.running_var.sqrt()
            bn.running_mean += 0.1 * std * torch.randn(c, generator=g)
            bn.running_var *= 0.8 + 0.4 * torch.rand(c, generator=g)
            bn.weight.copy_(0.6 + 0.8 * torch.rand(c, generator=g))
            bn.bias.copy_(0.2 * torch.randn(c, generator=g))
            bn.num_batches_tracked.fill_(3)
    model.eval()


def clear_kinks(model, x, margin=1e-3):
    """Moves BN shifts until no LeakyReLU input of the training-mode forward on x lies within
    `margin` of the kink at 0. Float32 round-off (different but equally valid summation orders
    in mocast and PyTorch) could otherwise flip an element between slope 1 and the negative
    slope, which changes every gradient upstream by ~0.5% and hides what the test compares."""
    for _ in range(50):
        probe = copy.deepcopy(model)
        set_dropout(probe, 0.0)
        outputs = {}
        for name, bn in probe.named_modules():
            if isinstance(bn, nn.BatchNorm1d):
                bn.register_forward_hook(lambda mod, i, o, name=name: outputs.__setitem__(name, o.detach()))
        probe.train()
        with torch.no_grad():
            probe(x)
        modules = dict(model.named_modules())
        moved = 0
        for name, z in outputs.items():
            close = (z.abs() < margin).any(dim=0)
            if close.any():
                with torch.no_grad():
                    modules[name].bias[close] += 4 * margin
                moved += int(close.sum())
        if moved == 0:
            return
    raise RuntimeError("could not move the LeakyReLU inputs away from the kink")


CASES = {
    # name: (spec, dataset)
    "ltd-h36m-10-10": (dict(arch="ltd", node_n=66, input_n=10, output_n=10, dct_n=15, hidden=256,
                            num_stage=12, dropout=0.5, joint_set="h36m-22"), "h36m"),
    "ltd-cmu-10-25": (dict(arch="ltd", node_n=75, input_n=10, output_n=25, dct_n=30, hidden=256,
                           num_stage=12, dropout=0.5, joint_set="cmu-25"), "cmu"),
    "dense-bottleneck-h36m-10-10": (dict(arch="dense", node_n=66, input_n=10, output_n=10, dct_n=15,
                                         hidden=256, num_stage=12, dropout=0.5, first_layer="bottleneck",
                                         growth=128, leaky_slope=0.01, joint_set="h36m-22"), "h36m"),
    # The keep reading at full width has about 51 M parameters; a narrower one tests the same layout.
    "dense-keep-cmu-10-25": (dict(arch="dense", node_n=75, input_n=10, output_n=25, dct_n=30,
                                  hidden=64, num_stage=4, dropout=0.5, first_layer="keep", growth=48,
                                  leaky_slope=0.2, joint_set="cmu-25"), "cmu"),
}

# Parameters whose gradients the C++ test compares (the first, a middle and the last layer).
GRAD_NAMES = {
    "ltd": ["gc1.weight", "gc1.att", "bn1.weight", "bn1.bias", "gcbs.5.gc2.att", "gcbs.11.bn2.weight",
            "gc7.weight", "gc7.att", "gc7.bias"],
    "dense": ["gc_in.weight", "gc_in.att", "bn_in.weight", "blocks.0.gc1.weight", "blocks.1.bn2.bias",
              "blocks.3.gc2.att", "gc_out.weight", "gc_out.att", "gc_out.bias"],
}


def make_case(out_dir, name, data_dir, seed):
    spec, dataset = CASES[name]
    os.makedirs(out_dir, exist_ok=True)
    torch.manual_seed(seed)
    T, inN, outN = spec["input_n"] + spec["output_n"], spec["input_n"], spec["output_n"]
    model = build(spec)
    calibration = real_windows(data_dir, dataset, T, 32, seed + 1)
    randomise(model, to_dct(calibration[:, pad_indices(inN, outN)], spec["dct_n"]), seed)

    truth = real_windows(data_dir, dataset, T, 6, seed + 2)           # [B, T, N]
    observed = truth[:, :inN].contiguous()
    padded = observed[:, pad_indices(inN, outN)]
    x = to_dct(padded, spec["dct_n"]).contiguous()                    # [B, N, dct]
    if spec["arch"] == "dense":
        clear_kinks(model, x)
    expected = {"observed": observed, "truth": truth, "input_dct": x}
    with torch.no_grad():
        model.eval()
        out = model(x)
        expected["output_eval"] = out
        expected["future_eval"] = from_dct(out, T)[:, inN:].contiguous()
        # PyTorch's own mixed precision (bfloat16 matrix products, float32 elsewhere where the
        # autocast policy says so): what mocast --precision bfloat16 is measured against.
        with torch.autocast("cpu", dtype=torch.bfloat16):
            out_bf16 = model(x)
        expected["future_bf16"] = from_dct(out_bf16.float(), T)[:, inN:].contiguous()

    # Training mode with dropout 0: batch statistics, running-stat updates and gradients.
    train_model = build(spec, dropout=0.0)
    train_model.load_state_dict(model.state_dict())
    train_model.train()
    out_train = train_model(x)
    loss = ltd_loss(from_dct(out_train, T), truth)
    loss.backward()
    expected["output_train"] = out_train.detach()
    expected["loss_train"] = loss.detach()
    params = dict(train_model.named_parameters())
    for g in GRAD_NAMES[spec["arch"]]:
        expected["grad." + g] = params[g].grad.detach().clone()
    buffers = dict(train_model.named_buffers())
    first_bn = "bn1" if spec["arch"] == "ltd" else "bn_in"
    last_bn = "gcbs.11.bn2" if spec["arch"] == "ltd" else "blocks.%d.bn2" % (spec["num_stage"] - 1)
    for b in (first_bn, last_bn):
        for k in ("running_mean", "running_var", "num_batches_tracked"):
            expected["after_train.%s.%s" % (b, k)] = buffers["%s.%s" % (b, k)].clone()
    expected["param_count"] = torch.tensor(sum(p.numel() for p in model.parameters()), dtype=torch.int64)

    torch.save(dict(model.state_dict()), os.path.join(out_dir, "state_dict.pt"))
    torch.save(expected, os.path.join(out_dir, "expected.pt"))
    with open(os.path.join(out_dir, "spec.json"), "w") as f:
        json.dump(dict(spec, dataset=dataset, grad_names=GRAD_NAMES[spec["arch"]],
                       bn_names=[first_bn, last_bn]), f, indent=1)


def count_configs():
    ltd = dict(arch="ltd", hidden=256, num_stage=12, dropout=0.5)
    dense = dict(arch="dense", hidden=256, num_stage=12, dropout=0.5, first_layer="bottleneck",
                 growth=128, leaky_slope=0.01)
    configs = {
        "ltd-h36m-dct15": dict(ltd, node_n=66, dct_n=15),
        "ltd-h36m-dct20": dict(ltd, node_n=66, dct_n=20),
        "ltd-h36m-dct30": dict(ltd, node_n=66, dct_n=30),
        "ltd-angle-dct20": dict(ltd, node_n=48, dct_n=20),
        "ltd-cmu-dct30": dict(ltd, node_n=75, dct_n=30),
        "dense-bottleneck-h36m-dct15": dict(dense, node_n=66, dct_n=15),
        "dense-bottleneck-cmu-dct30": dict(dense, node_n=75, dct_n=30),
        "dense-bottleneck-g256-h36m-dct15": dict(dense, node_n=66, dct_n=15, growth=256),
        "dense-bottleneck-g64-h36m-dct15": dict(dense, node_n=66, dct_n=15, growth=64),
        "dense-keep-g256-h36m-dct15": dict(dense, node_n=66, dct_n=15, first_layer="keep", growth=256),
        "dense-keep-g128-cmu-dct30": dict(dense, node_n=75, dct_n=30, first_layer="keep"),
    }
    return {name: dict(spec, learnable=learnable_count(spec)) for name, spec in configs.items()}


def make_checkpoints(out_dir, data_dir):
    """Files for `mocast import-pytorch` and the bad-checkpoint tests. Good ones: the zip
    OrderedDict, LTD's checkpoint layout, the legacy pre-1.6 format; bad ones: truncated (zip and
    legacy), another preset's shapes, NaN, Dense weights for --arch ltd. reference_io.pt holds an input and the
    eval output of the good model for it."""
    os.makedirs(out_dir, exist_ok=True)
    torch.manual_seed(11)
    spec, _ = CASES["ltd-h36m-10-10"]
    model = build(spec)
    randomise(model, to_dct(real_windows(data_dir, "h36m", 20, 32, 5)[:, pad_indices(10, 10)], 15), 12)
    sd = model.state_dict()  # an OrderedDict
    torch.save(sd, os.path.join(out_dir, "ordered_dict.pt"))
    x = to_dct(real_windows(data_dir, "h36m", 20, 4, 6)[:, pad_indices(10, 10)], 15).contiguous()
    with torch.no_grad():
        torch.save({"input_dct": x, "output_eval": model(x)}, os.path.join(out_dir, "reference_io.pt"))

    optimizer = torch.optim.Adam(model.parameters(), lr=5e-4)
    model.train()
    optimizer.zero_grad()
    ltd_loss(from_dct(model(x), 20), torch.zeros(4, 20, 66)).backward()
    optimizer.step()  # so that the optimizer state holds tensors, as in LTD's files
    # LTD's save_ckpt layout, with the weights of reference_io.pt (the step above changed the model).
    ltd = {"epoch": 3, "lr": 0.00048, "err": np.float64(12.3456),
           "state_dict": torch.load(os.path.join(out_dir, "ordered_dict.pt")),
           "optimizer": optimizer.state_dict()}
    torch.save(ltd, os.path.join(out_dir, "ltd_layout.pth.tar"))
    # The legacy file is what PyTorch 0.3.1 wrote: the old format and no num_batches_tracked.
    legacy = dict(ltd, state_dict={k: v for k, v in ltd["state_dict"].items()
                                   if not k.endswith("num_batches_tracked")})
    torch.save(legacy, os.path.join(out_dir, "legacy.pth.tar"), _use_new_zipfile_serialization=False)

    for name, cut in (("ordered_dict.pt", "truncated.pt"), ("legacy.pth.tar", "legacy_truncated.pth.tar")):
        with open(os.path.join(out_dir, name), "rb") as f:
            good = f.read()
        with open(os.path.join(out_dir, cut), "wb") as f:
            f.write(good[: len(good) // 2])
    nan = dict(torch.load(os.path.join(out_dir, "ordered_dict.pt")))
    nan["gcbs.3.gc1.weight"][7, 9] = float("nan")
    torch.save(nan, os.path.join(out_dir, "nan.pt"))
    other, _ = CASES["ltd-cmu-10-25"]
    torch.save(build(other).state_dict(), os.path.join(out_dir, "other_preset.pt"))
    dense, _ = CASES["dense-bottleneck-h36m-10-10"]
    torch.save(build(dense).state_dict(), os.path.join(out_dir, "dense.pt"))


def shared_data():
    return os.environ.get("MOCAST_SHARED_DATA") or os.path.join(
        os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "shared", "data")


def fixtures(out_dir):
    data_dir = shared_data()
    os.makedirs(out_dir, exist_ok=True)
    with open(os.path.join(out_dir, "counts.json"), "w") as f:
        json.dump(count_configs(), f, indent=1)
    for k, name in enumerate(CASES):
        make_case(os.path.join(out_dir, "cases", name), name, data_dir, 100 + 10 * k)
    make_checkpoints(os.path.join(out_dir, "checkpoints"), data_dir)


def run_checkpoints(triplets):
    """For each (CKPT_DIR, INPUT.pt, OUTPUT.pt): the checkpoint's model (torch.load +
    load_state_dict(strict=True), eval mode) on INPUT's input_dct, saved as {'output': ...};
    returns {CKPT_DIR: {keys, dtypes}} of the stored weights."""
    report = {}
    for ckpt_dir, input_path, output_path in triplets:
        model, _, weights = load_model(ckpt_dir)
        x = torch.load(input_path)["input_dct"]
        with torch.no_grad():
            torch.save({"output": model(x)}, output_path)
        report[ckpt_dir] = {"keys": list(weights.keys()),
                            "dtypes": sorted({str(v.dtype) for v in weights.values()})}
    return report
