"""Resume: two gloo processes that train 1 epoch, stop and resume for the 2nd end with the
weights of the same two processes training 2 epochs straight (the optimizer, the learning rate,
the epoch and every rank's dropout stream come back from the checkpoint; the windows from the
seed), and each rank saw the same windows in epoch 2."""
import os
import shutil
import unittest

import torch

import ddp_support as s


class Resume(unittest.TestCase):
    def test_one_plus_one_epochs_equal_two_straight(self):
        d = s.scratch("resume")
        straight, split = os.path.join(d, "straight"), os.path.join(d, "split")
        logs = os.path.join(d, "logs")
        s.torchrun(2, logs, "--config", s.TINY_CONFIG, "--out", straight,
                   "--log-windows", os.path.join(d, "windows-straight"))
        s.torchrun(2, logs, "--config", s.TINY_CONFIG, "--out", split, "--epochs", "1")
        shutil.copy(os.path.join(split, "weights.pt"), os.path.join(d, "epoch1-weights.pt"))
        # The config comes back from the checkpoint's meta.json, as with mocast train --resume.
        s.torchrun(2, logs, "--resume", split, "--log-windows", os.path.join(d, "windows-resumed"))

        a = torch.load(os.path.join(straight, "weights.pt"))
        b = torch.load(os.path.join(split, "weights.pt"))
        self.assertEqual(list(a), list(b))
        worst = max(float((a[k].double() - b[k].double()).abs().max()) for k in a)
        print("[ measured ] 1 + 1 epochs vs 2 straight: max weight difference %.3g" % worst)
        for k in a:
            self.assertTrue(torch.allclose(a[k].double(), b[k].double(), rtol=1e-6, atol=1e-7), k)
        for rank in (0, 1):
            w = [s.read_json(os.path.join(d, f, "epoch2-rank%d.json" % rank))["ids"]
                 for f in ("windows-straight", "windows-resumed")]
            self.assertEqual(w[0], w[1])
        ma = s.read_json(os.path.join(straight, "meta.json"))["training"]
        mb = s.read_json(os.path.join(split, "meta.json"))["training"]
        self.assertEqual(mb["epochs"], 2)
        self.assertEqual([h["lr"] for h in ma["history"]], [h["lr"] for h in mb["history"]])
        self.assertAlmostEqual(ma["history"][1]["train_loss_mm"], mb["history"][1]["train_loss_mm"], places=4)
        self.assertAlmostEqual(mb["history"][1]["lr"], 0.01 * 0.96)  # decayed once, at epoch 2
        # Epoch 2 really trained: the weights moved away from epoch 1's.
        first = torch.load(os.path.join(d, "epoch1-weights.pt"))
        moved = max(float((a[k] - first[k]).abs().max()) for k in a if a[k].is_floating_point())
        self.assertGreater(moved, 1e-4)


if __name__ == "__main__":
    unittest.main()
