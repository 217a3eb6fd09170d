"""Resume: two gloo processes that train 1 epoch, stop and resume for the 2nd end with the
weights of the same two processes training 2 epochs straight (the optimizer, the learning rate,
the epoch and every rank's dropout stream come back from the checkpoint; the windows from the
seed), and each rank saw the same windows in epoch 2. With "weight_average_decay" the average
comes back too."""
import json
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

    def test_the_weight_average_resumes_and_is_what_the_checkpoint_holds(self):
        d = s.scratch("resume-average")
        config = dict(s.read_json(s.TINY_CONFIG), weight_average_decay=0.9,
                      data_dir=os.path.join(s.DATA, "cmu"))
        config_path = os.path.join(d, "tiny-average.json")
        with open(config_path, "w") as f:
            json.dump(config, f)
        straight, split, logs = os.path.join(d, "straight"), os.path.join(d, "split"), os.path.join(d, "logs")
        s.torchrun(2, logs, "--config", config_path, "--out", straight)
        s.torchrun(2, logs, "--config", config_path, "--out", split, "--epochs", "1")
        s.torchrun(2, logs, "--resume", split)
        states = [torch.load(os.path.join(f, "ddp_state.pt")) for f in (straight, split)]
        for a, b in ((torch.load(os.path.join(f, "weights.pt")) for f in (straight, split)),
                     (st["training_weights"] for st in states)):
            for k in a:
                self.assertTrue(torch.allclose(a[k].double(), b[k].double(), rtol=1e-6, atol=1e-7), k)
        state = states[0]
        live, averaged = state["training_weights"], torch.load(os.path.join(straight, "weights.pt"))
        self.assertEqual(state["weight_average_steps"], 2 * (640 // 2) // 16)  # 20 steps a rank and epoch
        apart = max(float((live[k] - averaged[k]).abs().max()) for k in live
                    if live[k].is_floating_point() and "running" not in k)
        print("[ measured ] the average vs the live parameters after 2 epochs: max difference %.3g" % apart)
        self.assertGreater(apart, 1e-4)


if __name__ == "__main__":
    unittest.main()
