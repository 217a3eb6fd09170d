#!/usr/bin/python3
# The entry point that mocast's C++ tests run for siMLPe (fixtures, eval): its authors' model,
# rolling and evaluation written from docs/models.md §12 in python/mocast_torch/simlpe.py, the one
# Python implementation of mocast's models and data (reference_cli.py lists the commands).
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
from mocast_torch import reference_cli  # noqa: E402

if __name__ == "__main__":
    reference_cli.simlpe_main(sys.argv[1:])
