"""The torchrun trainer's "mirror" key (docs/models.md §4.1) on the real CMU training files: the
pool doubles, validation stays, and every bone of a mirrored file keeps the length that the rest
skeleton gives its partner bone in every frame, which fails when a joint is paired with the wrong
one. (tests/model/test_mirror.cpp checks that these partners are mocast's.)"""
import unittest

import numpy as np

import ddp_support as s
from mocast_torch import config, datasets, joint_sets, skeletons


class Mirror(unittest.TestCase):
    def test_the_pool_doubles_and_mirrored_bones_keep_their_lengths(self):
        c = config.read(s.TINY_CONFIG)
        c["holdout_named"], c["holdout_fraction"] = True, 0.1
        plain = datasets.TrainData(dict(c, mirror=False))
        mirrored = datasets.TrainData(dict(c, mirror=True))
        self.assertEqual(len(mirrored.train), 2 * len(plain.train))
        self.assertGreater(len(plain.validation), 0)
        self.assertEqual(list(mirrored.validation), list(plain.validation))
        parents, offsets = skeletons.skeleton("cmu")
        used = joint_sets.used_joints("cmu")
        source = joint_sets.mirror_nodes("cmu")
        bones = [(k, used.index(parents[j])) for k, j in enumerate(used) if parents[j] in used]
        self.assertGreater(len(bones), 10)
        n = len(plain.files)
        for i in range(0, plain.train_files, 5):
            first = mirrored.file_rows[n + i]
            rows = mirrored.nodes[first:first + 200].reshape(200, -1, 3)
            for child, parent in bones:
                partner = used[source[child]]
                self.assertEqual(parents[partner], used[source[parent]])
                length = np.linalg.norm(rows[:, child] - rows[:, parent], axis=1)
                np.testing.assert_allclose(length, np.linalg.norm(offsets[partner]), atol=0.05)


if __name__ == "__main__":
    unittest.main()
