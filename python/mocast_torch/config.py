"""Training configs (configs/train/*.json) with the keys, defaults and checks of mocast's
src/model/train_config.cpp, so that one file trains the same model under `mocast train` and
under torchrun. Unknown keys are errors; data_dir is taken relative to the config's folder.
BVH collections ("dataset": "bvh") are mocast's alone: this package reads exp-map text only.
"""
import json
import os

PRESETS = {  # name: (dataset, input_n, output_n, dct_n), as src/model/model_spec.cpp
    "h36m-3d-10-10": ("h36m", 10, 10, 15),
    "h36m-3d-10-25": ("h36m", 10, 25, 30),
    "cmu-3d-10-25": ("cmu", 10, 25, 30),
}
NODE_N = {"h36m": 66, "cmu": 75}

DEFAULTS = {
    "arch": "ltd", "dataset": "h36m", "input_n": 10, "output_n": 10, "dct_n": 15, "hidden": 256,
    "num_stage": 12, "dropout": 0.5, "first_layer": "bottleneck", "growth": 128,
    "leaky_slope": 0.01, "lr": 5e-4, "lr_decay_every": 2, "lr_gamma": 0.96, "max_norm": 1.0,
    "weight_decay": 0.0, "weight_average_decay": 0.0, "att_init": "uniform", "batch_size": 16, "epochs": 50, "seed": 1,
    "threads": 2, "train_subjects": [1, 6, 7, 8, 9], "validation_subjects": [11],
    "test_subject": 5, "holdout_fraction": 0.1, "max_train_windows": 0, "validation_stride": 1,
    "mirror": False,
    "half_weights": False,
}
OTHER_KEYS = {"name", "preset", "data_dir", "comment"}
BVH_KEYS = {"joint_set", "joint_map", "train_files", "validation_files", "test_files"}


def type_ok(v, default):
    """Numbers are numbers and names are names (a bool is no number here)."""
    if isinstance(default, bool):
        return isinstance(v, bool)
    if isinstance(v, bool):
        return False
    if isinstance(default, int):
        return isinstance(v, int)
    if isinstance(default, float):
        return isinstance(v, (int, float))
    if isinstance(default, list):
        return isinstance(v, list) and all(isinstance(x, int) and not isinstance(x, bool) for x in v)
    return isinstance(v, type(default))


class ConfigError(ValueError):
    def __init__(self, path, key, what):
        super().__init__(f"{path}:0:0: error: config '{key}' {what}\n"
                         "hint: see configs/train/*.json for examples")


def from_json(j, path, base_dir):
    """The settings as a dict: every key of DEFAULTS, name, data_dir (absolute), spec (the model:
    arch, node_n, input_n, output_n, dct_n, hidden, num_stage, dropout, Dense-GCN's three),
    dataset, source (the JSON as read) and holdout_named (whether the file names holdout_fraction,
    which CMU needs to validate at all)."""
    def bad(key, what):
        return ConfigError(path, key, what)
    if not isinstance(j, dict):
        raise bad("(top level)", "must be a JSON object")
    for key in j:
        if key not in DEFAULTS and key not in OTHER_KEYS and key not in BVH_KEYS:
            raise bad(key, "is not a known setting")
    if j.get("dataset") == "bvh":
        raise bad("dataset", "bvh is trained by mocast train only; mocast_torch reads the H3.6M "
                             "and CMU exp-map text")
    c = dict(DEFAULTS)
    if j.get("dataset", "h36m") not in ("h36m", "cmu"):
        raise bad("dataset", "must be h36m, cmu or bvh")
    for key in BVH_KEYS:
        if key in j:
            raise bad(key, 'is for "dataset": "bvh" only')
    c["dataset"] = j.get("dataset", "h36m")
    if "preset" in j:
        if j["preset"] not in PRESETS:
            raise bad("preset", "must be h36m-3d-10-10, h36m-3d-10-25 or cmu-3d-10-25")
        dataset, c["input_n"], c["output_n"], c["dct_n"] = PRESETS[j["preset"]]
        if dataset != c["dataset"]:
            raise bad("preset", f"is for {dataset}, not {c['dataset']}")
    for key, default in DEFAULTS.items():
        if key in j and key != "dataset":
            if not type_ok(j[key], default):
                raise bad(key, "has a value of the wrong type")
            c[key] = j[key]
    c["name"] = j.get("name", "")
    if c["arch"] not in ("ltd", "dense"):
        raise bad("arch", "must be ltd or dense")
    if c["first_layer"] not in ("keep", "bottleneck"):
        raise bad("first_layer", "must be keep or bottleneck")
    if c["att_init"] not in ("uniform", "identity"):
        raise bad("att_init", "must be uniform or identity")
    if not j.get("data_dir"):
        raise bad("data_dir", "is missing")
    c["data_dir"] = os.path.normpath(os.path.join(base_dir, j["data_dir"]))
    if not c["name"]:
        raise bad("name", "is missing")
    seq_len = c["input_n"] + c["output_n"]
    if c["dct_n"] < 1 or c["dct_n"] > seq_len:
        raise bad("dct_n", "must be 1 to input_n + output_n")
    if c["input_n"] < 1 or c["output_n"] < 1:
        raise bad("input_n/output_n", "must be at least 1")
    if c["batch_size"] < 2:
        raise bad("batch_size", "must be at least 2 (BatchNorm needs two samples)")
    if c["epochs"] < 1:
        raise bad("epochs", "must be at least 1")
    if not 1 <= c["threads"] <= 256:
        raise bad("threads", "must be 1 to 256")
    if c["lr"] <= 0:
        raise bad("lr", "must be positive")
    if c["weight_decay"] < 0:
        raise bad("weight_decay", "must be 0 or more")
    if not 0 <= c["weight_average_decay"] < 1:
        raise bad("weight_average_decay", "must be in [0, 1)")
    if not 0 <= c["holdout_fraction"] < 1:
        raise bad("holdout_fraction", "must be in [0, 1)")
    if c["validation_stride"] < 1:
        raise bad("validation_stride", "must be at least 1")
    c["source"] = j
    c["holdout_named"] = "holdout_fraction" in j
    c["spec"] = {k: c[k] for k in ("arch", "input_n", "output_n", "dct_n", "hidden", "num_stage",
                                   "dropout", "first_layer", "growth", "leaky_slope")}
    c["spec"]["node_n"] = NODE_N[c["dataset"]]
    return c


def read(path):
    with open(path) as f:
        try:
            j = json.load(f)
        except json.JSONDecodeError as e:
            raise ValueError(f"{path}:{e.lineno}:{e.colno}: error: config is not valid JSON: {e.msg}\n"
                             "hint: check for a missing comma or quote near that position") from None
    return from_json(j, path, os.path.dirname(os.path.abspath(path)))
