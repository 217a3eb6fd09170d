#!/usr/bin/python3
# Converts a PyTorch checkpoint that LibTorch and mocast cannot read directly, above all the
# legacy (pre-1.6, non-zip) `.pth.tar` files that LearnTrajDep and HisRepItself saved, into a
# zip-format state dict of float32 tensors that `mocast import-pytorch` reads (docs/models.md §11.3).
#
#   /usr/bin/python3 tools/convert_legacy_checkpoint.py IN.pth.tar OUT.pt
#
# Loads IN with torch.load(map_location='cpu'), takes ['state_dict'] when IN is a training
# checkpoint ({'epoch', 'lr', 'err', 'state_dict', 'optimizer'}), makes every floating tensor
# float32 and contiguous, adds `num_batches_tracked` (0) to BatchNorm layers that lack it (files
# from PyTorch < 0.4.1) and saves a plain dict with the zip serialisation. Needs PyTorch.
import sys


def convert(source, target):
    import torch

    try:
        checkpoint = torch.load(source, map_location="cpu", weights_only=False)
    except TypeError:  # PyTorch < 1.13 has no weights_only
        checkpoint = torch.load(source, map_location="cpu")
    state = checkpoint.get("state_dict", checkpoint) if isinstance(checkpoint, dict) else None
    if state is None and hasattr(checkpoint, "state_dict"):
        state = checkpoint.state_dict()  # a whole pickled nn.Module
    if not isinstance(state, dict):
        raise SystemExit(f"{source}: holds a {type(checkpoint).__name__}, not a state dict")
    out = {}
    for name, value in state.items():
        if not torch.is_tensor(value):
            continue  # stray metadata next to the weights
        value = value.detach().cpu()
        out[name] = (value.float() if value.is_floating_point() else value).contiguous().clone()
    if not out:
        raise SystemExit(f"{source}: the state dict holds no tensors")
    for name in list(out):
        if name.endswith(".running_mean"):
            tracked = name[: -len("running_mean")] + "num_batches_tracked"
            out.setdefault(tracked, torch.tensor(0, dtype=torch.long))
    torch.save(out, target, _use_new_zipfile_serialization=True)
    return len(out)


def main():
    if len(sys.argv) != 3:
        raise SystemExit("usage: convert_legacy_checkpoint.py IN.pth.tar OUT.pt")
    count = convert(sys.argv[1], sys.argv[2])
    print(f"wrote {sys.argv[2]}: {count} tensors")


if __name__ == "__main__":
    main()
