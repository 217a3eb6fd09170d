"""One config, one model, under either trainer (docs/training-on-a-cluster.md): every committed
H3.6M and CMU config reads under the torchrun trainer, except those that name a key only
`mocast train` honours (a fine-tune's "init_weights", "frame_step", "padding", "slowed"), which
are refused with such a key named rather than trained as a different model. `mocast train` reads them all (tests/model: the configs' tests)."""
import glob
import json
import os
import unittest

import ddp_support as s
from mocast_torch import config

MOCAST_ONLY = ("init_weights", "frame_step", "padding", "slowed")


class ConfigKeys(unittest.TestCase):
    def test_dataset_configs_read_or_name_the_key_they_cannot_honour(self):
        read = refused = 0
        for path in sorted(glob.glob(os.path.join(s.SOURCE, "configs", "train", "*.json"))):
            with open(path) as f:
                j = json.load(f)
            if j.get("dataset") == "bvh":
                continue  # mocast's alone, refused as such
            only = [k for k in MOCAST_ONLY if k in j]
            with self.subTest(config=os.path.basename(path)):
                if not only:
                    self.assertTrue(config.read(path)["name"])
                    read += 1
                    continue
                with self.assertRaises(config.ConfigError) as e:
                    config.read(path)
                named = [k for k in only if f"'{k}' is not a known setting" in str(e.exception)]
                self.assertTrue(named, str(e.exception))
                refused += 1
        self.assertGreater(read, 5)
        self.assertGreater(refused, 3)  # the fine-tunes, the padded and the 24 Hz ones

    def test_slowed_is_refused_in_a_config_that_reads_without_it(self):
        with open(s.TINY_CONFIG) as f:
            j = json.load(f)
        config.from_json(j, s.TINY_CONFIG, os.path.dirname(s.TINY_CONFIG))
        with self.assertRaises(config.ConfigError) as e:
            config.from_json(dict(j, slowed=[0.5]), s.TINY_CONFIG, os.path.dirname(s.TINY_CONFIG))
        self.assertIn("'slowed' is not a known setting", str(e.exception))
        self.assertIn("hint:", str(e.exception))


if __name__ == "__main__":
    unittest.main()
