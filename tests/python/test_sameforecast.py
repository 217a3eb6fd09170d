"""Same weights, same forecast: for the committed checkpoints (LearnTraj and Dense-GCN, H3.6M
and CMU, one padded at constant velocity and one at damped velocity), the package's model gives
the forecast `mocast predict --json` prints, on real windows, within 1e-5 of the forecast's
scale."""
import os
import unittest

import numpy as np

import ddp_support as s
from mocast_torch import checkpoint, predict

CASES = [  # checkpoint, clip, first observed frames (25 Hz)
    ("ltd-h36m-3d-10-10", "h36m/S5/walking_1.txt", (100, 731)),
    ("dense-h36m-3d-10-10", "h36m/S5/phoning_2.txt", (40, 512)),
    ("ltd-cmu-3d-10-25", "cmu/test/basketball/basketball_1.txt", (100, 240)),
    ("dense-cmu-3d-10-25", "cmu/test/running/running_1.txt", (12, 40)),
    # Constant-velocity padding (docs/models.md §3.2): on this clip, holding the last frame
    # instead gives a forecast far outside the tolerance.
    ("dense-h36m-bandai-cv-inplace-a-3d-10-10", "h36m/S5/walking_1.txt", (100, 300)),
    # Damped-velocity padding: the last step carried on, halving every frame.
    ("extra/ltd-h36m-damped-3d-10-10", "h36m/S5/walking_1.txt", (100, 731)),
]


class SameForecast(unittest.TestCase):
    def test_committed_checkpoints(self):
        for name, clip, starts in CASES:
            ckpt = os.path.join(s.SOURCE, "assets", "checkpoints", name)
            loaded = checkpoint.load_model(ckpt)[:2]
            path = os.path.join(s.DATA, clip)
            for start in starts:
                with self.subTest(checkpoint=name, start=start):
                    theirs = s.mocast_json("predict", "--checkpoint", ckpt, "--clip", path,
                                           "--start", str(start), "--json")
                    ours = predict.forecast(ckpt, path, start, loaded)
                    a = np.array(theirs["predicted_mm"])
                    b = np.array(ours["predicted_mm"])
                    self.assertEqual(a.shape, b.shape)
                    # mocast prints mm to 3 decimals; 1e-5 of the scale is far above that.
                    relative = np.abs(a - b).max() / np.abs(b).max()
                    moved = np.abs(b - np.array(ours["ground_truth_mm"])).max()
                    print("[ measured ] %s start %d: max difference %.2g mm, %.2g of the scale"
                          % (name, start, np.abs(a - b).max(), relative))
                    self.assertLess(relative, 1e-5)
                    self.assertGreater(moved, 1.0)  # a real forecast, not the ground truth


if __name__ == "__main__":
    unittest.main()
