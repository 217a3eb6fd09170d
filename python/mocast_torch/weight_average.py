"""An exponential moving average of the weights during training, as mocast's
src/model/weight_average.cpp keeps it (docs/models.md §4.3): the parameters and the floating-point
buffers, decay min(decay, (1 + n) / (10 + n)) at step n. Validation, the test table and the
checkpoint's weights.pt see the average; training moves the live weights."""
import torch


class WeightAverage:
    def __init__(self, model, decay, steps=0):
        self.live = [p.data for p in model.parameters()]
        self.live += [b for b in model.buffers() if b.is_floating_point()]
        self.average = [t.detach().clone() for t in self.live]
        self.decay, self.steps = decay, steps

    def update(self):
        """Folds the model's current weights into the average, after an optimizer step."""
        self.steps += 1
        d = min(self.decay, (1.0 + self.steps) / (10.0 + self.steps))
        with torch.no_grad():
            for a, t in zip(self.average, self.live):
                a.mul_(d).add_(t, alpha=1.0 - d)

    def swap(self):
        """Exchanges the model's weights with the average (again to exchange them back)."""
        with torch.no_grad():
            for a, t in zip(self.average, self.live):
                held = t.clone()
                t.copy_(a)
                a.copy_(held)
