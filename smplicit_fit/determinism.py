"""Same seed, same numbers, however many threads torch uses.

Torch's CPU index_put with accumulate (the backward of every `x[index]`) adds with atomics across threads, so
two same-seed fits differ by a rounding in some gradient; Adam's normalised steps grow that to 1e-3 in a
garment code within 40 iterations. The sorted kernels torch switches to in deterministic mode add in a fixed
order, at a small cost in time."""
import contextlib

import torch


@contextlib.contextmanager
def deterministic_kernels():
    """Deterministic torch kernels inside the block or decorated function (warn-only, for an op that has
    none); the caller's setting after."""
    enabled = torch.are_deterministic_algorithms_enabled()
    warn_only = torch.is_deterministic_algorithms_warn_only_enabled()
    torch.use_deterministic_algorithms(True, warn_only=True)
    try:
        yield
    finally:
        torch.use_deterministic_algorithms(enabled, warn_only=warn_only)
