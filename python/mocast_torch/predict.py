"""One forecast from scratch, as `mocast predict --json` gives it: FK of the clip at 25 Hz, the
window observed from frame START, padding + DCT + the model + IDCT, the used joints written into
the ground truth and the twins copied. `python3 -m mocast_torch.predict CKPT_DIR CLIP START`
prints {predicted_mm, ground_truth_mm} ([output_n][joints][3]) as JSON.
"""
import json
import sys

import torch

from . import checkpoint, fk, joint_sets
from .dct import from_dct, padded, to_dct


def forecast(ckpt_dir, clip, start, model_and_meta=None):
    model, meta = model_and_meta or checkpoint.load_model(ckpt_dir)[:2]
    dataset = joint_sets.DATASET_OF_SET[meta["joint_set"]]
    inn, outn = meta["input_n"], meta["output_n"]
    seq = fk.positions_25hz(clip, dataset)  # [frames, joints, 3]
    used = joint_sets.used_joints(dataset)
    nodes = torch.from_numpy(seq[start:start + inn, used].reshape(1, inn, -1)).float()
    with torch.no_grad():
        padding = meta.get("hyper", {}).get("padding", "last-frame")
        out = model(to_dct(padded(nodes, outn, padding), meta["dct_n"]))
    future = from_dct(out, inn + outn)[0, inn:].double().numpy().reshape(outn, len(used), 3)
    truth = seq[start + inn:start + inn + outn]
    return {"predicted_mm": joint_sets.fill_prediction(truth, future, dataset).tolist(),
            "ground_truth_mm": truth.tolist()}


def main(argv=None):
    a = sys.argv[1:] if argv is None else argv
    if len(a) != 3:
        sys.exit("usage: python3 -m mocast_torch.predict CKPT_DIR CLIP START")
    json.dump(forecast(a[0], a[1], int(a[2])), sys.stdout)
    sys.stdout.write("\n")


if __name__ == "__main__":
    main()
