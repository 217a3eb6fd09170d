"""mocast checkpoint folders: `weights.pt` (torch.save of a name → tensor dict, mocast's
state_dict names) and `meta.json` in the schema of src/model/checkpoint_meta.cpp, written
atomically the way mocast writes them (a sibling temporary folder swapped in; an interrupted swap
leaves DIR.previous, which readers fall back to).
"""
import collections
import json
import os
import shutil

import torch

from . import joint_sets, models

MAGIC = "mocast-checkpoint"
FORMAT_VERSION = 1
FPS_CONVENTION = {
    "h36m": "every second frame of the 50 Hz files, labelled 40 ms apart (LearnTrajDep)",
    "cmu": "every second frame of the (about 120 Hz) CMU files, labelled 40 ms apart (LearnTrajDep)",
}
SKELETON_JOINTS = {"h36m": 32, "cmu": 38}


def resolve_folder(path):
    """DIR, or DIR.previous where a swap was interrupted between its two renames."""
    if not os.path.isdir(path) and os.path.isdir(path + ".previous"):
        return path + ".previous"
    return path


def spec_from_meta(meta):
    h = meta["hyper"]
    return dict(arch=meta["arch"], node_n=meta["node_n"], dct_n=meta["dct_n"], hidden=h["hidden"],
                num_stage=h["num_stage"], dropout=h["dropout"], first_layer=h.get("first_layer"),
                growth=h.get("growth"), leaky_slope=h.get("leaky_slope"),
                input_n=meta["input_n"], output_n=meta["output_n"])


def read_meta(ckpt_dir):
    with open(os.path.join(resolve_folder(ckpt_dir), "meta.json")) as f:
        meta = json.load(f)
    if meta.get("magic") != MAGIC or meta.get("format_version") != FORMAT_VERSION:
        raise ValueError(f"{ckpt_dir}/meta.json: not a mocast checkpoint (format {FORMAT_VERSION})")
    return meta


def load_model(ckpt_dir, device="cpu"):
    """(model in eval mode, meta, the weights as stored); weights load strictly, as float32."""
    folder = resolve_folder(ckpt_dir)
    meta = read_meta(folder)
    model = models.build(spec_from_meta(meta))
    weights = torch.load(os.path.join(folder, meta["weights"]["file"]), map_location="cpu")
    model.load_state_dict({k: v.float() if v.is_floating_point() else v for k, v in weights.items()},
                          strict=True)
    model.to(device).eval()
    return model, meta, weights


def weights_float32(model):
    """The state dict as mocast reads it: CPU tensors, floating ones float32, in module order."""
    return collections.OrderedDict(
        (k, v.detach().cpu().float().contiguous() if v.is_floating_point() else v.detach().cpu())
        for k, v in model.state_dict().items())


def meta_json(name, spec, dataset, training, evaluation, weights_dtype="float32"):
    hyper = {"hidden": spec["hidden"], "num_stage": spec["num_stage"], "dropout": spec["dropout"]}
    if spec["arch"] == "dense":
        hyper.update(first_layer=spec["first_layer"], growth=spec["growth"],
                     leaky_slope=spec["leaky_slope"])
    return {"magic": MAGIC, "format_version": FORMAT_VERSION, "name": name, "arch": spec["arch"],
            "hyper": hyper, "node_n": spec["node_n"], "dct_n": spec["dct_n"],
            "input_n": spec["input_n"], "output_n": spec["output_n"], "dataset": dataset,
            "joint_set": joint_sets.SET_OF_DATASET[dataset],
            "skeleton": {"format": dataset, "joints": SKELETON_JOINTS[dataset]},
            "units": "mm", "fps": 25.0, "fps_convention": FPS_CONVENTION[dataset],
            "parameters": models.learnable_count(spec),
            "weights": {"file": "weights.pt", "dtype": weights_dtype},
            "training": training, "evaluation": evaluation}


def write_folder(path, files):
    """files: name → bytes, or name → callable(file path) that writes it. Atomic as mocast's
    writeCheckpointFolder: fill a sibling folder, move DIR to DIR.previous, the new one to DIR,
    then drop DIR.previous."""
    path = os.path.normpath(path)
    parent = os.path.dirname(path)
    if parent:
        os.makedirs(parent, exist_ok=True)
    staging = "%s.tmp-%d" % (path, os.getpid())
    shutil.rmtree(staging, ignore_errors=True)
    os.makedirs(staging)
    try:
        for name, content in files.items():
            target = os.path.join(staging, name)
            if callable(content):
                content(target)
            else:
                with open(target, "wb") as f:
                    f.write(content)
            with open(target, "rb+") as f:
                os.fsync(f.fileno())
    except BaseException:
        shutil.rmtree(staging, ignore_errors=True)
        raise
    previous = path + ".previous"
    shutil.rmtree(previous, ignore_errors=True)
    if os.path.exists(path):
        os.rename(path, previous)
    os.rename(staging, path)
    shutil.rmtree(previous, ignore_errors=True)


def save(path, model, meta, extra=None):
    """A checkpoint folder: weights.pt, meta.json and the trainer's own files (extra)."""
    files = {"weights.pt": lambda p: torch.save(weights_float32(model), p),
             "meta.json": (json.dumps(meta, indent=1) + "\n").encode()}
    files.update(extra or {})
    write_folder(path, files)
