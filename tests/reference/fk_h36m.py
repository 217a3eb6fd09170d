#!/usr/bin/python3
# The entry point that mocast's C++ tests run for exp-map forward kinematics at 25 Hz.
# The code lives in python/mocast_torch (reference_cli.py lists the commands): the one
# Python implementation of mocast's models and data, written from the specification.
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
from mocast_torch import reference_cli  # noqa: E402

if __name__ == "__main__":
    reference_cli.fk_main(sys.argv[1:])
