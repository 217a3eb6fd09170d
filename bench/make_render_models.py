#!/usr/bin/python3
# Untrained stand-ins for the memory run of scripts/bench render, while no trained checkpoints
# are committed: LtdGCN and DenseGCN for cmu-3d-10-25 from python/mocast_torch/models.py
# (seed 1), saved as torch.save(dict(state_dict)) for `mocast import-pytorch`. Same sizes and
# forward cost as trained ones; the predictions are meaningless.
#   make_render_models.py OUTDIR   → OUTDIR/ltd.pt, OUTDIR/dense.pt
import os
import sys

import torch

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
from mocast_torch import models  # noqa: E402

out = sys.argv[1]
os.makedirs(out, exist_ok=True)
for arch in ("ltd", "dense"):
    torch.manual_seed(1)
    spec = dict(arch=arch, node_n=75, dct_n=30, hidden=256, num_stage=12, dropout=0.5,
                first_layer="bottleneck", growth=128, leaky_slope=0.01)
    torch.save(dict(models.build(spec).state_dict()), os.path.join(out, arch + ".pt"))
