"""mocast_torch: mocast's two GCNs, its data pipeline and its checkpoints in plain PyTorch.

It trains the models of `configs/train/*.json` with DistributedDataParallel under torchrun
(`mocast_torch.train`), scores them with LearnTrajDep's ltd8 protocol (`mocast_torch.eval`) and
writes checkpoint folders that `mocast eval`, `view` and `export` open unchanged. It is also the
independent PyTorch reference that mocast's C++ tests compare against (tests/reference/*.py are
thin entry points into it), so it is written from the specification and never calls mocast.
Only Debian's python3-torch and python3-numpy are needed.
"""
