"""Shared by the tests in tests/python: where things are (from the environment ctest sets, see
CMakeLists.txt), scratch folders under the build tree, and running torchrun and mocast."""
import json
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.environ.get("MOCAST_SOURCE_DIR", os.path.join(HERE, "..", ".."))
BUILD = os.environ.get("MOCAST_BUILD_DIR", os.path.join(SOURCE, "build"))
DATA = os.environ.get("MOCAST_SHARED_DATA", os.path.join(SOURCE, "..", "shared", "data"))
MOCAST = os.environ.get("MOCAST_BIN", os.path.join(BUILD, "mocast"))
PYTHON = os.environ.get("MOCAST_TORCH_PYTHON", sys.executable)
TINY_CONFIG = os.path.join(HERE, "tiny-cmu-ltd.json")


def scratch(name):
    d = os.path.join(BUILD, "test-scratch", "ddp", name)
    shutil.rmtree(d, ignore_errors=True)
    os.makedirs(d)
    return d


def env():
    e = dict(os.environ)
    e["PYTHONPATH"] = os.pathsep.join([os.path.join(SOURCE, "python")] +
                                      [p for p in [e.get("PYTHONPATH")] if p])
    return e


def run(cmd, **kw):
    r = subprocess.run(cmd, capture_output=True, text=True, env=env(), **kw)
    if r.returncode != 0:
        raise AssertionError("%s failed (%d):\n%s\n%s" % (" ".join(cmd), r.returncode, r.stdout[-3000:],
                                                          r.stderr[-6000:]))
    return r


def torchrun(nproc, log_dir, *args):
    """torchrun --standalone (a free port, so tests may run side by side) on the CPU. Debian 12's
    torch 1.13 under Python 3.11 cannot parse torchrun's default --redirects/--tee of 0 (3.11's
    IntFlag no longer lists the zero member), so both are given as 2: the workers' stderr goes to
    log_dir and is echoed here."""
    return run([PYTHON, "-m", "torch.distributed.run", "--standalone", "--nproc_per_node", str(nproc),
                "--redirects", "2", "--tee", "2", "--log_dir", log_dir,
                "-m", "mocast_torch.train", "--device", "cpu", "--threads", "1"] + list(args))


def mocast_json(*args):
    return json.loads(run([MOCAST] + list(args)).stdout)


def package_json(module, *args):
    return json.loads(run([PYTHON, "-m", "mocast_torch." + module] + list(args)).stdout)


def read_json(path):
    with open(path) as f:
        return json.load(f)
