#!/usr/bin/python3
# The PyTorch peer of bench_model: the same measurements on python/mocast_torch's LtdGCN,
# DenseGCN and SiMLPe (the package the C++ tests use as their reference; imported, not copied)
# under Debian's python3-torch, with the same data, batches and thread count. One JSON object per
# measurement, the same fields as bench_model.
#   model_peer.py --threads T [--round N] [--min-seconds S] [--arch ltd|dense|simlpe]...
#                 [--preset P]...
import argparse
import json
import os
import sys
import time

import torch

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
from mocast_torch import config as ref_config, dct as ref_dct, models as ref_models  # noqa: E402
from mocast_torch import simlpe as ref_simlpe  # noqa: E402
from mocast_torch.dct import ltd_loss  # noqa: E402

CLIP_FRAMES = 1500
ROLLING_BATCH = 256
SIMLPE_PRESET = "h36m-3d-50-25"  # siMLPe's window: 50 observed, 25 rolled
PRESETS = {  # mocast's presets (src/model/model_spec.cpp)
    "h36m-3d-10-10": dict(node_n=66, input_n=10, output_n=10, dct_n=15),
    "cmu-3d-10-25": dict(node_n=75, input_n=10, output_n=25, dct_n=30),
}


def synthetic_clip(frames, nodes):
    """The same formula as bench_model's syntheticClip (mm)."""
    t = torch.arange(frames, dtype=torch.float64).unsqueeze(1)
    k = torch.arange(nodes, dtype=torch.float64).unsqueeze(0)
    return (300.0 * torch.sin(0.05 * t + 0.7 * k) + 10.0 * k).float()


def windows(clip, batch, length):
    starts = CLIP_FRAMES - length + 1
    return torch.stack([clip[(7 * b) % starts:(7 * b) % starts + length] for b in range(batch)])


def native_bfloat16():
    """AVX512_BF16, as bench_model's cpuHasNativeBfloat16 (src/model/precision.cpp)."""
    try:
        with open("/proc/cpuinfo") as f:
            return any(line.startswith("flags") and " avx512_bf16" in line for line in f)
    except OSError:
        return False


TRAIN_B256_WARM_UPS = 3  # as bench_model (kTrainB256WarmUps): steps until the heap stops growing


def time_it(f, min_seconds, min_iterations, warm_ups=1):
    for _ in range(warm_ups):  # untimed calls, as bench_model's timeIt
        f()
    iterations, start, cpu_start = 0, time.perf_counter(), time.process_time()
    elapsed = 0.0
    while iterations < min_iterations or elapsed < min_seconds:
        f()
        iterations += 1
        elapsed = time.perf_counter() - start
    return elapsed / iterations, (time.process_time() - cpu_start) / iterations, iterations


def shipped_spec(arch, preset):
    """The network of the shipped config, as bench_model's shippedConfig: configs/train/
    DATASET-ARCH-REST.json for preset DATASET-REST, read by the package's config reader."""
    dataset, rest = preset.split("-", 1)
    return ref_config.read(f"configs/train/{dataset}-{arch}-{rest}.json")["spec"]


def bench_one(args, arch, preset):
    p = PRESETS[preset]
    spec = shipped_spec(arch, preset)
    torch.manual_seed(1)
    model = ref_models.build(spec)
    n, inn, outn = p["node_n"], p["input_n"], p["output_n"]
    seq = inn + outn
    clip = synthetic_clip(CLIP_FRAMES, n)
    # DCT matrices made once, as LTD's training script does (dct.to_dct rebuilds them per call).
    dct_m, idct_m = ref_dct.get_dct_matrix(seq)
    dct = torch.from_numpy(dct_m[:p["dct_n"]]).float()
    idct = torch.from_numpy(idct_m[:, :p["dct_n"]]).float()
    pad = ref_dct.pad_indices(inn, outn)

    def forward(observed):  # [B, inn, N] → trajectories [B, seq, N]
        coeffs = torch.matmul(dct, observed[:, pad]).transpose(1, 2)
        return torch.matmul(idct, model(coeffs).transpose(1, 2))

    def emit(kind, batch, timing, samples):
        seconds, cpu_seconds, iterations = timing
        print(json.dumps(dict(impl="pytorch", round=args.round, threads=args.threads, arch=arch,
                              preset=preset, kind=kind, batch=batch, seconds=seconds,
                              cpu_seconds=cpu_seconds, iterations=iterations, samples=samples)),
              flush=True)

    optimizer = torch.optim.Adam(model.parameters(), lr=5e-4)
    model.train()
    for batch in (16, 256):
        if args.train_batch and batch != args.train_batch:
            continue
        target = windows(clip, batch, seq)
        observed = target[:, :inn]

        def step():
            loss = ltd_loss(forward(observed), target)
            optimizer.zero_grad()
            loss.backward()
            torch.nn.utils.clip_grad_norm_(model.parameters(), 1.0)
            optimizer.step()
        emit(f"train_b{batch}", batch,
             time_it(step, args.min_seconds, 1 if batch == 256 else 5,
                     TRAIN_B256_WARM_UPS if batch == 256 else 1), batch)
    if args.train_batch:
        return

    model.eval()
    with torch.no_grad():
        for batch in (1, 256):
            observed = windows(clip, batch, inn)
            emit(f"eval_b{batch}", batch,
                 time_it(lambda: forward(observed)[:, inn:].contiguous(), args.min_seconds,
                         20 if batch == 1 else 1), batch)

        starts = CLIP_FRAMES - seq + 1
        observed = torch.stack([clip[s:s + inn] for s in range(starts)])

        def rolling():
            for s in range(0, starts, ROLLING_BATCH):
                forward(observed[s:s + ROLLING_BATCH])[:, inn:].contiguous()
        # One pass, no untimed one: eval_b256 warmed the same path up.
        emit("rolling_1500", ROLLING_BATCH, time_it(rolling, 0.0, 1, 0), starts)

        # PyTorch's own mixed precision for the rows mocast runs in bfloat16 on such a CPU.
        if native_bfloat16():
            with torch.autocast("cpu", dtype=torch.bfloat16):
                for batch in (1, 256):
                    observed_b = windows(clip, batch, inn)
                    emit(f"eval_b{batch}_bf16", batch,
                         time_it(lambda: forward(observed_b)[:, inn:].float().contiguous(),
                                 args.min_seconds, 20 if batch == 1 else 1), batch)
                emit("rolling_1500_bf16", ROLLING_BATCH, time_it(rolling, 0.0, 1, 0), starts)


def bench_simlpe(args):
    """siMLPe in eval mode under torch.no_grad(): one network call at batch 1 (metres in and out,
    as bench_model's eval_b1_step), the rolled 25 frames from mm at batch 1 and 256, and every
    window start of the clip in batches of 256 (mocast_torch.simlpe.rolled)."""
    torch.manual_seed(1)
    model = ref_simlpe.SiMLPe().eval()
    inn, outn, n = ref_simlpe.INPUT_N, ref_simlpe.OUTPUT_N, ref_simlpe.FEATURES
    clip = synthetic_clip(CLIP_FRAMES, n)

    def emit(kind, batch, timing, samples):
        seconds, cpu_seconds, iterations = timing
        print(json.dumps(dict(impl="pytorch", round=args.round, threads=args.threads, arch="simlpe",
                              preset=SIMLPE_PRESET, kind=kind, batch=batch, seconds=seconds,
                              cpu_seconds=cpu_seconds, iterations=iterations, samples=samples)),
              flush=True)

    with torch.no_grad():
        window = windows(clip, 1, inn) / 1000.0
        emit("eval_b1_step", 1, time_it(lambda: model(window), args.min_seconds, 20), 1)
        for batch in (1, 256):
            observed = windows(clip, batch, inn)
            emit(f"eval_b{batch}", batch,
                 time_it(lambda: ref_simlpe.rolled(model, observed, outn), args.min_seconds,
                         20 if batch == 1 else 1), batch)
        starts = CLIP_FRAMES - (inn + outn) + 1
        observed = torch.stack([clip[s:s + inn] for s in range(starts)])

        def rolling():
            for s in range(0, starts, ROLLING_BATCH):
                ref_simlpe.rolled(model, observed[s:s + ROLLING_BATCH], outn)
        emit("rolling_1500", ROLLING_BATCH, time_it(rolling, 0.0, 1, 0), starts)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--threads", type=int, required=True)
    ap.add_argument("--round", type=int, default=0)
    ap.add_argument("--min-seconds", type=float, default=1.0)
    ap.add_argument("--arch", action="append")
    ap.add_argument("--preset", action="append")
    ap.add_argument("--train-batch", type=int, default=0,
                    help="that training row only (for profiling it)")
    args = ap.parse_args()
    # Fixed explicitly, as bench_model does with at::set_num_threads / set_num_interop_threads.
    torch.set_num_threads(args.threads)
    torch.set_num_interop_threads(1)
    archs = args.arch or ["ltd", "dense", "simlpe"]
    presets = args.preset or ["cmu-3d-10-25", "h36m-3d-10-10"]
    for preset in [p for p in presets if p != SIMLPE_PRESET]:
        for arch in [a for a in archs if a != "simlpe"]:
            bench_one(args, arch, preset)
    # siMLPe on its own preset, once, as bench_model runs it.
    if "simlpe" in archs and (not args.preset or SIMLPE_PRESET in args.preset) and not args.train_batch:
        bench_simlpe(args)
    print(json.dumps(dict(impl="pytorch", kind="versions", torch=torch.__version__,
                          threads=torch.get_num_threads(), round=args.round)), flush=True)


if __name__ == "__main__":
    main()
