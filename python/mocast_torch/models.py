"""LearnTraj's GCN (LtdGCN) and Dense-GCN (DenseGCN) as torch.nn.Modules in PyTorch's [B, N, F]
layout, with nn.BatchNorm1d over the flattened N·F vector (channel n·F + f).

The state_dict names are mocast's (src/model/gcn_modules.h), so weights move both ways unchanged:
LtdGCN `gc1.* bn1.* gcbs.{i}.gc1/bn1/gc2/bn2.* gc7.*`, DenseGCN `gc_in.* bn_in.*
blocks.{l}.gc1/bn1/gc2/bn2.* gc_out.*`. Both take and return DCT coefficients [B, N, dct_n]; the
global residual (+ input) is inside forward().
"""
import math

import torch
from torch import nn


class GraphConvolution(nn.Module):
    """y = att @ (x @ weight) + bias; every tensor from U(±1/sqrt(out_features))."""

    def __init__(self, in_features, out_features, node_n, device=None):
        super().__init__()
        self.weight = nn.Parameter(torch.empty(in_features, out_features, device=device))
        self.att = nn.Parameter(torch.empty(node_n, node_n, device=device))
        self.bias = nn.Parameter(torch.empty(out_features, device=device))
        stdv = 1.0 / math.sqrt(out_features)
        for p in (self.weight, self.att, self.bias):
            p.data.uniform_(-stdv, stdv)

    def forward(self, x):
        return torch.matmul(self.att, torch.matmul(x, self.weight)) + self.bias


def flat_bn(bn, y):
    """BatchNorm1d over the flattened node × feature vector (channel n·F + f)."""
    b, n, f = y.shape
    return bn(y.reshape(b, n * f)).reshape(b, n, f)


class GCBlock(nn.Module):
    def __init__(self, features, p_dropout, node_n, device=None):
        super().__init__()
        self.gc1 = GraphConvolution(features, features, node_n, device)
        self.bn1 = nn.BatchNorm1d(node_n * features, device=device)
        self.gc2 = GraphConvolution(features, features, node_n, device)
        self.bn2 = nn.BatchNorm1d(node_n * features, device=device)
        self.do = nn.Dropout(p_dropout)
        self.act_f = nn.Tanh()

    def forward(self, x):
        y = self.do(self.act_f(flat_bn(self.bn1, self.gc1(x))))
        y = self.do(self.act_f(flat_bn(self.bn2, self.gc2(y))))
        return y + x


class LtdGCN(nn.Module):
    def __init__(self, dct_n, hidden, p_dropout, num_stage, node_n, device=None):
        super().__init__()
        self.gc1 = GraphConvolution(dct_n, hidden, node_n, device)
        self.bn1 = nn.BatchNorm1d(node_n * hidden, device=device)
        self.gcbs = nn.ModuleList([GCBlock(hidden, p_dropout, node_n, device) for _ in range(num_stage)])
        self.gc7 = GraphConvolution(hidden, dct_n, node_n, device)
        self.do = nn.Dropout(p_dropout)
        self.act_f = nn.Tanh()

    def forward(self, x):
        y = self.do(self.act_f(flat_bn(self.bn1, self.gc1(x))))
        for block in self.gcbs:
            y = block(y)
        return self.gc7(y) + x


class DenseBlock(nn.Module):
    """GC(C_l → mid) → BN → LeakyReLU → Dropout → GC(mid → g) → BN → LeakyReLU → Dropout."""

    def __init__(self, width, mid, growth, node_n, device=None):
        super().__init__()
        self.gc1 = GraphConvolution(width, mid, node_n, device)
        self.bn1 = nn.BatchNorm1d(node_n * mid, device=device)
        self.gc2 = GraphConvolution(mid, growth, node_n, device)
        self.bn2 = nn.BatchNorm1d(node_n * growth, device=device)


class DenseGCN(nn.Module):
    """Block l sees the concatenation (feature axis) of the input layer's and every earlier
    block's output; the output layer sees all of them; the global residual + x stays. The first
    GC of a block keeps its input width ("keep") or narrows it to the growth ("bottleneck")."""

    def __init__(self, dct_n, hidden, p_dropout, num_stage, node_n, first_layer, growth, slope,
                 device=None):
        super().__init__()
        self.gc_in = GraphConvolution(dct_n, hidden, node_n, device)
        self.bn_in = nn.BatchNorm1d(node_n * hidden, device=device)
        blocks, width = [], hidden
        for _ in range(num_stage):
            mid = width if first_layer == "keep" else growth
            blocks.append(DenseBlock(width, mid, growth, node_n, device))
            width += growth
        self.blocks = nn.ModuleList(blocks)
        self.gc_out = GraphConvolution(width, dct_n, node_n, device)
        self.act = nn.LeakyReLU(slope)
        self.do = nn.Dropout(p_dropout)

    def layer(self, gc, bn, x):
        return self.do(self.act(flat_bn(bn, gc(x))))

    def forward(self, x):
        features = [self.layer(self.gc_in, self.bn_in, x)]
        for b in self.blocks:
            z = self.layer(b.gc1, b.bn1, torch.cat(features, dim=2))
            features.append(self.layer(b.gc2, b.bn2, z))
        return self.gc_out(torch.cat(features, dim=2)) + x


def build(spec, dropout=None, device=None):
    """spec: arch, node_n, dct_n, hidden, num_stage, dropout (+ first_layer, growth, leaky_slope)."""
    p = spec["dropout"] if dropout is None else dropout
    if spec["arch"] == "ltd":
        return LtdGCN(spec["dct_n"], spec["hidden"], p, spec["num_stage"], spec["node_n"], device)
    return DenseGCN(spec["dct_n"], spec["hidden"], p, spec["num_stage"], spec["node_n"],
                    spec["first_layer"], spec["growth"], spec["leaky_slope"], device)


def learnable_count(spec):
    model = build(spec, device="meta")  # shapes only, no storage
    return int(sum(p.numel() for p in model.parameters()))


def add_identity_to_adjacencies(model):
    """"att_init": "identity": every layer then starts close to a per-node map."""
    with torch.no_grad():
        for name, p in model.named_parameters():
            if name.endswith("att"):
                p.add_(torch.eye(p.shape[0], device=p.device))
