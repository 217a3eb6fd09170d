"""Which training windows each rank takes in an epoch.

torch's DistributedSampler, seeded with the config's seed and set_epoch(epoch) every epoch,
shuffles all windows the same way on every rank and deals rank r every W-th one from r. With
max_train_windows M, each rank keeps the first M // W of its share: together the first
(M // W) · W windows of that epoch's shuffle, as mocast train keeps the first M of its own (a
different shuffle: mocast's std::shuffle is not reproduced here). The same seed and world size
give the same windows per rank.
"""
import itertools

from torch.utils.data import DistributedSampler


class EpochWindows:
    def __init__(self, n_windows, world_size, rank, seed, max_windows=0):
        # drop_last: every rank gets as many windows (no padded repeats), so the ranks' shares are
        # disjoint and they all take the same number of steps (a rank one step short would
        # leave the others waiting in the gradient all-reduce).
        self.sampler = DistributedSampler(range(n_windows), num_replicas=world_size, rank=rank,
                                          shuffle=True, seed=seed, drop_last=True)
        per_rank = len(self.sampler)
        if max_windows > 0:
            per_rank = min(per_rank, max_windows // world_size)
        self.per_rank = per_rank
        self.world_size = world_size

    def epoch(self, epoch):
        """This rank's window indices (into the training windows) for the epoch."""
        self.sampler.set_epoch(epoch)
        return list(itertools.islice(iter(self.sampler), self.per_rank))

    @property
    def epoch_size(self):
        return self.per_rank * self.world_size
