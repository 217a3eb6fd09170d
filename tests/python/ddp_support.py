"""Shared by the tests in tests/python: where things are (from the environment ctest sets, see
CMakeLists.txt), scratch folders under the build tree, and running torchrun and mocast."""
import glob
import json
import os
import shutil
import signal
import subprocess
import sys
import time
import uuid

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.environ.get("MOCAST_SOURCE_DIR", os.path.join(HERE, "..", ".."))
BUILD = os.environ.get("MOCAST_BUILD_DIR", os.path.join(SOURCE, "build"))
DATA = os.environ.get("MOCAST_SHARED_DATA", os.path.join(SOURCE, "..", "shared", "data"))
MOCAST = os.environ.get("MOCAST_BIN", os.path.join(BUILD, "mocast"))
PYTHON = os.environ.get("MOCAST_TORCH_PYTHON", sys.executable)
TINY_CONFIG = os.path.join(HERE, "tiny-cmu-ltd.json")
# Each command the tests start gets this long (seconds): far more than any of them takes on a
# busy machine, far less than ctest's limit, so a hang fails its test with the logs.
TIMEOUT = float(os.environ.get("MOCAST_DDP_TIMEOUT", "120"))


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


def tail(path, chars=3000):
    try:
        with open(path, errors="replace") as f:
            return f.read()[-chars:]
    except OSError as e:
        return "(unreadable: %s)" % e


def run(cmd, logs=lambda: "", timeout=None, **kw):
    """cmd with a time limit. It runs in its own session, so that on timeout every process it
    started (torchrun's workers too) is killed. Before that, its children get SIGUSR1, which
    mocast_torch.train answers with every thread's Python stack in its log. logs() gives the
    text that the failure adds (each rank's log)."""
    timeout = TIMEOUT if timeout is None else timeout
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env(),
                         start_new_session=True, **kw)
    try:
        out, err = p.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        try:
            children = subprocess.run(["pgrep", "-P", str(p.pid)], capture_output=True, text=True,
                                      timeout=10).stdout.split()
        except (OSError, subprocess.SubprocessError):
            children = []
        for child in children:
            try:
                os.kill(int(child), signal.SIGUSR1)
            except (OSError, ValueError):
                pass
        time.sleep(2)  # for the stacks to reach the logs
        try:
            os.killpg(p.pid, signal.SIGKILL)
        except ProcessLookupError:  # it ended meanwhile
            pass
        out, err = p.communicate()
        raise AssertionError("%s did not finish in %g s; killed it and its children:\n%s\n%s\n%s" % (
            " ".join(cmd), timeout, out[-3000:], err[-6000:], logs())) from None
    if p.returncode != 0:
        raise AssertionError("%s failed (%d):\n%s\n%s\n%s" % (" ".join(cmd), p.returncode, out[-3000:],
                                                              err[-6000:], logs()))
    return subprocess.CompletedProcess(cmd, p.returncode, out, err)


def torchrun(nproc, log_dir, *args):
    """torchrun on the CPU, with its own rendezvous on a free port (localhost:0): torch 1.13's
    --standalone always takes the same fixed port, so two tests side by side would share one
    rendezvous store or fail to bind it. Debian 12's torch 1.13 under Python 3.11 cannot parse
    torchrun's default --redirects/--tee of 0 (3.11's IntFlag no longer lists the zero member), so
    both are given as 2: the workers' stderr goes to log_dir and is echoed here. A failure or a
    timeout shows the tail of each rank's log."""
    run_id = "mocast-test-" + uuid.uuid4().hex[:12]

    def rank_logs():
        # torchrun writes LOG_DIR/<run id>_<suffix>/attempt_<n>/<local rank>/stderr.log
        paths = sorted(glob.glob(os.path.join(log_dir, run_id + "_*", "attempt_*", "*", "std*.log")))
        return "\n".join("--- %s (tail):\n%s" % (os.path.relpath(p, log_dir), tail(p))
                         for p in paths) or "(no rank logs under %s)" % log_dir

    return run([PYTHON, "-m", "torch.distributed.run", "--nnodes", "1", "--rdzv_backend", "c10d",
                "--rdzv_endpoint", "localhost:0", "--rdzv_id", run_id, "--nproc_per_node", str(nproc),
                "--redirects", "2", "--tee", "2", "--log_dir", log_dir,
                "-m", "mocast_torch.train", "--device", "cpu", "--threads", "1"] + list(args),
               logs=rank_logs)


def mocast_json(*args):
    return json.loads(run([MOCAST] + list(args)).stdout)


def package_json(module, *args):
    return json.loads(run([PYTHON, "-m", "mocast_torch." + module] + list(args)).stdout)


def read_json(path):
    with open(path) as f:
        return json.load(f)
