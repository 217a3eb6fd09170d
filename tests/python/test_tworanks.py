"""Two gloo processes train a tiny CMU config for one epoch; the ranks' windows are disjoint and
together the epoch; `mocast eval` opens the checkpoint as it is and scores it within 0.01 mm of
the package's own ltd8 eval (and of the table the trainer put in meta.json)."""
import os
import unittest

import ddp_support as s
from mocast_torch import config, datasets
from mocast_torch.sampler import EpochWindows


class TwoRanks(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = s.scratch("two-ranks")
        cls.out = os.path.join(cls.dir, "run")
        cls.windows = os.path.join(cls.dir, "windows")
        s.torchrun(2, os.path.join(cls.dir, "logs"), "--config", s.TINY_CONFIG, "--out", cls.out,
                   "--epochs", "1", "--log-windows", cls.windows)

    def test_ranks_see_disjoint_windows_whose_union_is_the_epoch(self):
        logs = [s.read_json(os.path.join(self.windows, "epoch1-rank%d.json" % r)) for r in (0, 1)]
        c = config.read(s.TINY_CONFIG)
        ids = [set(log["ids"]) for log in logs]
        self.assertEqual(len(ids[0]), c["max_train_windows"] // 2)
        self.assertEqual(len(ids[1]), c["max_train_windows"] // 2)
        self.assertFalse(ids[0] & ids[1])
        # The epoch: the first max_train_windows of the seeded shuffle, as one process takes it.
        n = logs[0]["training_windows"]
        self.assertEqual(n, len(datasets.TrainData(c).train))
        epoch = EpochWindows(n, 1, 0, c["seed"], c["max_train_windows"]).epoch(0)
        self.assertEqual(ids[0] | ids[1], set(epoch))
        # The same seed and world size give the same windows per rank.
        for r in (0, 1):
            again = EpochWindows(n, 2, r, c["seed"], c["max_train_windows"]).epoch(0)
            self.assertEqual(again, logs[r]["ids"])

    def test_meta_says_how_it_was_trained(self):
        meta = s.read_json(os.path.join(self.out, "meta.json"))
        t = meta["training"]
        self.assertEqual(t["trainer"], "pytorch-ddp")
        self.assertEqual(t["world_size"], 2)
        self.assertEqual(t["device"], "cpu")
        self.assertGreater(t["wall_time_s"], 0)
        self.assertEqual(t["epochs"], 1)
        self.assertEqual(meta["weights"]["dtype"], "float32")
        self.assertEqual(t["history"][0]["train_windows"], 640)

    def test_mocast_eval_opens_it_and_agrees_with_the_package(self):
        data = os.path.join(s.DATA, "cmu")
        theirs = s.mocast_json("eval", "--checkpoint", self.out, "--data", data, "--json")
        ours = s.package_json("eval", "--checkpoint", self.out, "--data", data, "--json")
        recorded = s.read_json(os.path.join(self.out, "meta.json"))["evaluation"]
        self.assertEqual(theirs["horizons_ms"], ours["horizons_ms"])
        self.assertEqual(theirs["actions"], ours["actions"])
        mine = {r["action"]: r for r in ours["rows"]}
        trained = {r["action"]: r for r in recorded["rows"]}
        worst = 0.0
        for row in theirs["rows"]:
            self.assertEqual(row["model"], "ltd-cmu-tiny")
            self.assertEqual(row["windows"], mine[row["action"]]["windows"])
            for a, b, c in zip(row["mpjpe_mm"], mine[row["action"]]["mpjpe_mm"],
                               trained[row["action"]]["mpjpe_mm"]):
                worst = max(worst, abs(a - b), abs(a - c))
        print("[ measured ] mocast eval vs mocast_torch.eval: max %.4f mm per cell" % worst)
        self.assertLess(worst, 0.01)
        # The trained model is not zero velocity, so the agreement says something.
        zero = s.mocast_json("eval", "--zero-velocity", "--data", data, "--json")
        zv = [r for r in zero["rows"] if r["action"] == "average"][0]["mpjpe_mm"]
        avg = mine["average"]["mpjpe_mm"]
        self.assertGreater(max(abs(a - b) for a, b in zip(avg, zv)), 0.5)


if __name__ == "__main__":
    unittest.main()
