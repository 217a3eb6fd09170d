"""Training past one machine: `torchrun --nproc_per_node N -m mocast_torch.train --config
configs/train/X.json --out DIR` trains the config's model with DistributedDataParallel (NCCL on
GPUs, gloo on CPU) on mocast's windows, loss and schedule (src/model/trainer.cpp), and writes a
mocast checkpoint folder every epoch that `mocast eval`, `view` and `export` open unchanged.

Each rank takes the config's batch_size per step (global batch N × batch_size, PyTorch's
convention); --split-batch divides it across the ranks instead, so that the global batch and the
steps per epoch are those of `mocast train`. The learning rate is never scaled.
"""
import argparse
import faulthandler
import gc
import json
import os
import shlex
import signal
import socket
import subprocess
import sys
import time
import traceback
import weakref

import torch
import torch.distributed as dist
from torch.nn.parallel import DistributedDataParallel

from . import checkpoint, config as configs, datasets, models, protocol, scoring
from .dct import Window, ltd_loss
from .sampler import EpochWindows
from .weight_average import WeightAverage

# optimizer, epoch, lr, every rank's RNG (and with an average, the live weights): what --resume needs
STATE_FILE = "ddp_state.pt"
VALIDATION_BATCH = 256


def parse_args(argv):
    ap = argparse.ArgumentParser(
        prog="torchrun --nproc_per_node N -m mocast_torch.train",
        description="Train a LearnTraj GCN or Dense-GCN from a mocast training config with "
                    "DistributedDataParallel; writes a mocast checkpoint folder every epoch.")
    ap.add_argument("--config", help="training config, e.g. configs/train/cmu-ltd-3d-10-25.json")
    ap.add_argument("--out", help="checkpoint folder (default runs/<name>, or the --resume folder)")
    ap.add_argument("--resume", metavar="DIR", help="continue from this checkpoint folder (read by rank 0)")
    ap.add_argument("--epochs", type=int, help="train up to this many epochs (overrides the config)")
    ap.add_argument("--device", choices=["cpu", "cuda"],
                    help="default: cuda where available (NCCL), else cpu (gloo)")
    ap.add_argument("--threads", type=int,
                    help="intra-op threads per process (default: the config's threads shared "
                         "among this node's processes, at least 1)")
    ap.add_argument("--split-batch", action="store_true",
                    help="each rank takes batch_size / world_size windows per step, so the global "
                         "batch is the config's")
    ap.add_argument("--log-windows", metavar="DIR",
                    help="write each rank's training windows of every epoch to "
                         "DIR/epoch<E>-rank<R>.json")
    ap.add_argument("--json", action="store_true", help="print one JSON object per epoch on stdout")
    return ap.parse_args(argv)


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def init_distributed(device_kind):
    """(rank, world size, local rank, local world size, device); without torchrun's variables a
    world of one, so `python3 -m mocast_torch.train` works too."""
    if "RANK" not in os.environ:
        os.environ.update(RANK="0", WORLD_SIZE="1", LOCAL_RANK="0", LOCAL_WORLD_SIZE="1",
                          MASTER_ADDR="127.0.0.1", MASTER_PORT=str(free_port()))
    rank, world = int(os.environ["RANK"]), int(os.environ["WORLD_SIZE"])
    local_rank = int(os.environ.get("LOCAL_RANK", "0"))
    local_world = int(os.environ.get("LOCAL_WORLD_SIZE", "1"))
    if device_kind == "cuda":
        torch.cuda.set_device(local_rank)
        device, backend = torch.device("cuda", local_rank), "nccl"
    else:
        device, backend = torch.device("cpu"), "gloo"
    dist.init_process_group(backend)
    return rank, world, local_rank, local_world, device


def git_revision():
    try:
        out = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True,
                             timeout=10)
        return out.stdout.strip() or "unknown"
    except (OSError, subprocess.SubprocessError):
        return "unknown"


def broadcast(obj, rank):
    box = [obj if rank == 0 else None]
    dist.broadcast_object_list(box, src=0)
    return box[0]


def rng_state(device):
    return {"torch": torch.get_rng_state(),
            "cuda": torch.cuda.get_rng_state(device) if device.type == "cuda" else None}


def dropout_seed(seed, rank, epochs_done=0):
    """Each rank's own dropout stream, from the seed alone (a fresh start, or a resume on another
    world size, where the saved streams do not fit)."""
    return seed + 7919 * (rank + 1) + 104729 * epochs_done


def say(rank, text):
    if rank == 0:
        print(text, file=sys.stderr, flush=True)


def leave_group(ddp_alive, rank):
    """Destroys the process group once DDP is gone (ddp_alive: a weak reference to it).

    DDP's C++ Reducer holds the process group. Were the Reducer the last holder, freeing DDP
    would destroy the group with the GIL held: ProcessGroupGloo then joins its worker threads,
    and a worker that is still freeing the last collective's tensors waits for the GIL, so the
    rank never exits. Destroyed from Python, the group is torn down with the GIL released."""
    gc.collect()  # DDP's reference cycles, if any, so that the Reducer goes now
    if ddp_alive() is not None:
        print(f"warning: rank {rank}: DistributedDataParallel is still referenced; the process "
              "group may outlive destroy_process_group", file=sys.stderr, flush=True)
    dist.destroy_process_group()


def load_resume(resume_dir, config_path):
    """Rank 0: the config (the file, or the one the checkpoint records) and the saved state."""
    folder = checkpoint.resolve_folder(resume_dir)
    meta = checkpoint.read_meta(folder)
    state = torch.load(os.path.join(folder, STATE_FILE), map_location="cpu")
    weights = torch.load(os.path.join(folder, meta["weights"]["file"]), map_location="cpu")
    if config_path:
        source, config_dir = None, None
    else:
        source, config_dir = meta["training"]["config"], meta["training"]["config_dir"]
    return {"state": state, "weights": weights, "config": source, "config_dir": config_dir}


def validation_loss(model, window, nodes, offsets, rows, device):
    """LTD's val: the training loss over this rank's validation windows (sum, count), eval mode."""
    total = torch.zeros(2, dtype=torch.float64, device=device)
    model.eval()
    with torch.no_grad():
        for s in range(0, len(rows), VALIDATION_BATCH):
            r = rows[s:s + VALIDATION_BATCH]
            target = nodes[r[:, None] + offsets[None, :]]
            out = model(window.coefficients(target[:, :window.input_n]))
            total[0] += ltd_loss(window.trajectories(out), target).double() * len(r)
            total[1] += len(r)
    model.train()
    return total


def main(argv=None):
    args = parse_args(sys.argv[1:] if argv is None else argv)
    if hasattr(signal, "SIGUSR1"):  # a stuck rank tells where it is: kill -USR1 PID
        faulthandler.register(signal.SIGUSR1, all_threads=True)
    if not args.config and not args.resume:
        sys.exit("command-line:1:0: error: mocast_torch.train needs --config or --resume\n"
                 "hint: torchrun --nproc_per_node 2 -m mocast_torch.train --config configs/train/NAME.json")
    device_kind = args.device or ("cuda" if torch.cuda.is_available() else "cpu")
    rank, world, local_rank, local_world, device = init_distributed(device_kind)
    started = time.time()
    revision = git_revision()

    resumed = broadcast(load_resume(args.resume, args.config) if args.resume and rank == 0 else None,
                        rank) if args.resume else None
    if args.config:
        c = configs.read(args.config)
        config_dir = os.path.dirname(os.path.abspath(args.config))
    else:
        config_dir = resumed["config_dir"]
        c = configs.from_json(resumed["config"], os.path.join(args.resume, "meta.json"), config_dir)
    if args.epochs:
        c["epochs"] = args.epochs
    out_dir = args.out or args.resume or os.path.join("runs", c["name"])
    threads = args.threads or max(1, c["threads"] // local_world)
    torch.set_num_threads(threads)
    if args.split_batch and c["batch_size"] % world:
        sys.exit(f"error: --split-batch: batch_size {c['batch_size']} does not divide among {world} ranks")
    batch = c["batch_size"] // world if args.split_batch else c["batch_size"]
    if batch < 2:
        sys.exit(f"error: {batch} window per rank and step; BatchNorm needs two")

    say(rank, f"loading {c['dataset']} data from {c['data_dir']} ...")
    data = datasets.TrainData(c)
    for note in data.notes:
        say(rank, "note: " + note)
    test_set = None
    if rank == 0:  # the test protocol runs on rank 0 only
        test_set = protocol.TestSet(c["dataset"], c["data_dir"], c["input_n"], c["test_subject"])

    spec = c["spec"]
    torch.manual_seed(c["seed"])  # the same initial weights on every rank
    model = models.build(spec)
    if c["att_init"] == "identity":
        models.add_identity_to_adjacencies(model)
    first_epoch, lr, wall_before, best_validation, history = 0, c["lr"], 0.0, 1e30, []
    state = resumed["state"] if resumed else None
    if state:  # with an average, weights.pt holds it and the state the live weights
        model.load_state_dict(state.get("training_weights", resumed["weights"]), strict=True)
        first_epoch, lr = state["epochs_done"], state["lr"]
        wall_before, best_validation = state["wall_time_s"], state["best_validation_mm"]
        history = state["history"]
    model.to(device)
    average = None
    if c["weight_average_decay"] > 0:
        average = WeightAverage(model, c["weight_average_decay"])
        if state:
            average.swap()
            model.load_state_dict(resumed["weights"], strict=True)
            average.swap()
            average.steps = state.get("weight_average_steps", 0)
    # DDP broadcasts rank 0's parameters and buffers here, and its buffers before every forward.
    ddp = DistributedDataParallel(model, device_ids=[local_rank] if device.type == "cuda" else None)
    optimizer = torch.optim.Adam(model.parameters(), lr=c["lr"], weight_decay=c["weight_decay"])
    if state:
        optimizer.load_state_dict(state["optimizer"])
        for group in optimizer.param_groups:
            group["lr"] = lr
        if len(state["rng"]) == world:
            torch.set_rng_state(state["rng"][rank]["torch"])
            if device.type == "cuda" and state["rng"][rank]["cuda"] is not None:
                torch.cuda.set_rng_state(state["rng"][rank]["cuda"], device)
        else:
            say(rank, f"note: the checkpoint was written by {len(state['rng'])} ranks, not {world}; "
                      "dropout streams restart from the seed")
            torch.manual_seed(dropout_seed(c["seed"], rank, first_epoch))
        say(rank, f"resuming after epoch {first_epoch} (lr {lr:.6g})")
    else:
        torch.manual_seed(dropout_seed(c["seed"], rank))

    window = Window(c["input_n"], c["output_n"], c["dct_n"], device)
    nodes = torch.from_numpy(data.nodes).to(device)
    offsets = torch.arange(window.seq_len, device=device)
    windows = EpochWindows(len(data.train), world, rank, c["seed"], c["max_train_windows"])
    validation_rows = torch.from_numpy(data.validation[rank::world]).to(device)
    say(rank, f"{c['name']}: {spec['arch']}, {models.learnable_count(spec)} parameters, "
              f"{len(data.train)} training windows from {data.train_files} files ({windows.epoch_size} "
              f"per epoch), validation: {data.validation_kind} ({len(data.validation)} windows); "
              f"{world} ranks on {device_kind}, {batch} windows per rank and step, {threads} threads each")
    for epoch in range(first_epoch, c["epochs"]):
        epoch_start = time.time()
        if (epoch + 1) % c["lr_decay_every"] == 0:  # LTD: decay at the start of every 2nd epoch
            lr *= c["lr_gamma"]
            for group in optimizer.param_groups:
                group["lr"] = lr
        ids = windows.epoch(epoch)
        if args.log_windows:
            os.makedirs(args.log_windows, exist_ok=True)
            with open(os.path.join(args.log_windows, f"epoch{epoch + 1}-rank{rank}.json"), "w") as f:
                json.dump({"epoch": epoch + 1, "rank": rank, "world_size": world,
                           "epoch_size": windows.epoch_size, "training_windows": len(data.train),
                           "ids": ids, "names": data.window_names(data.train[ids])}, f)
        rows = torch.from_numpy(data.train[ids]).to(device)
        model.train()
        sums = torch.zeros(2, dtype=torch.float64, device=device)  # loss × windows, windows
        dist.barrier()
        loop_start, cpu_start = time.perf_counter(), time.process_time()
        for s in range(0, len(rows), batch):
            r = rows[s:s + batch]
            if len(r) < 2:  # LTD skips batches of one (BatchNorm needs two); every rank alike
                continue
            target = nodes[r[:, None] + offsets[None, :]]
            out = ddp(window.coefficients(target[:, :window.input_n]))
            loss = ltd_loss(window.trajectories(out), target)
            optimizer.zero_grad()
            loss.backward()
            torch.nn.utils.clip_grad_norm_(model.parameters(), c["max_norm"])
            optimizer.step()
            if average:
                average.update()
            sums[0] += loss.detach().double() * len(r)
            sums[1] += len(r)
        cpu = torch.tensor([time.process_time() - cpu_start], dtype=torch.float64, device=device)
        dist.all_reduce(sums)
        loop_seconds = time.perf_counter() - loop_start
        dist.all_reduce(cpu)  # every rank's process CPU time in the loop, all threads
        train_loss = float(sums[0] / sums[1]) if sums[1] > 0 else None
        # Every rank validates (and rank 0 saves) rank 0's BatchNorm statistics.
        for b in model.buffers():
            dist.broadcast(b, 0)
        training_weights = None
        if average:  # from here to the save, the model holds the average (rank 0's buffers)
            if rank == 0:  # the one that saves them
                training_weights = {k: v.detach().cpu().clone() for k, v in model.state_dict().items()}
            average.swap()
            for b in model.buffers():
                dist.broadcast(b, 0)
        val = validation_loss(model, window, nodes, offsets, validation_rows, device)
        dist.all_reduce(val)
        validation = float(val[0] / val[1]) if val[1] > 0 else None
        rngs = [None] * world
        dist.all_gather_object(rngs, rng_state(device))
        if rank != 0:
            if average:
                average.swap()
            continue
        table = scoring.evaluate_model(model, dict(spec, name=c["name"]), test_set, device)
        seconds = time.time() - epoch_start
        wall_before += seconds
        test = table["rows"][-1]["mpjpe_mm"]
        record = {"epoch": epoch + 1, "lr": lr, "train_loss_mm": train_loss,
                  "validation_mm": validation, "test_mpjpe_mm": test, "seconds": seconds,
                  "train_windows": int(sums[1]), "train_loop_s": loop_seconds,
                  "train_loop_cpu_s": float(cpu[0]),
                  "samples_per_s": float(sums[1]) / loop_seconds if loop_seconds > 0 else None}
        history.append(record)
        say(rank, "epoch %d/%d  lr %.6f  train %.2f mm  val %s  test %s mm (%s ms)  %.1f s, %.1f samples/s"
            % (epoch + 1, c["epochs"], lr, train_loss or 0, "%.2f mm" % validation if validation else "-",
               "/".join("%.1f" % v for v in test), "/".join(map(str, table["horizons_ms"])), seconds,
               record["samples_per_s"] or 0))
        if args.json:
            print(json.dumps(record), flush=True)
        training = {
            "trainer": "pytorch-ddp",
            "command": "torchrun -m mocast_torch.train " + " ".join(
                shlex.quote(a) for a in (sys.argv[1:] if argv is None else argv)),
            "config": c["source"], "config_dir": config_dir, "epochs": epoch + 1,
            "wall_time_s": wall_before, "threads": threads, "seed": c["seed"],
            "batch_size": c["batch_size"], "batch_per_rank": batch, "global_batch": batch * world,
            "world_size": world, "device": device_kind,
            "device_name": torch.cuda.get_device_name(device) if device.type == "cuda" else "cpu",
            "backend": dist.get_backend(), "torch_version": torch.__version__,
            "git_revision": revision, "train_files": data.train_files,
            "train_windows": len(data.train), "validation": data.validation_kind,
            "validation_windows": len(data.validation), "notes": data.notes,
            "final_validation_mpjpe_mm": validation, "final_test_mpjpe_mm": test,
            "history": history}
        meta = checkpoint.meta_json(c["name"], spec, c["dataset"], training, table)
        is_best = validation is not None and validation < best_validation
        if is_best:
            best_validation = validation
        train_state = {"epochs_done": epoch + 1, "lr": lr, "optimizer": optimizer.state_dict(),
                       "rng": rngs, "world_size": world, "wall_time_s": wall_before,
                       "best_validation_mm": best_validation, "history": history}
        if average:
            train_state["training_weights"] = training_weights
            train_state["weight_average_steps"] = average.steps
        checkpoint.save(out_dir, model, meta,
                        {STATE_FILE: lambda p, s=train_state: torch.save(s, p)})
        if is_best:  # DIR-best, as mocast train keeps LTD's lowest-validation epoch
            meta["training"]["kept_epoch"] = "the lowest validation error of the epochs so far"
            checkpoint.save(os.path.normpath(out_dir) + "-best", model, meta)
        if average:
            average.swap()
    dist.barrier()
    say(rank, f"done: {out_dir} ({time.time() - started:.1f} s)")
    ddp_alive = weakref.ref(ddp)
    del ddp  # first, so that the Reducer does not take the process group with it (leave_group)
    leave_group(ddp_alive, rank)


if __name__ == "__main__":
    try:
        main()
    except Exception:
        # A failed rank must exit for torchrun to stop the others, and unwinding would free DDP
        # with the process group inside it, which can hang as leave_group says.
        traceback.print_exc()
        sys.stdout.flush()
        sys.stderr.flush()
        os._exit(1)
