"""A reproducible uniform subset of scan vertices, to cap the cost of fitting very dense scans."""
import numpy as np


def subsample_indices(n: int, max_points: int, seed: int = 0) -> np.ndarray:
    """Sorted indices (min(n, max_points),) int64 of a uniform random subset drawn without replacement.

    The same (n, max_points, seed) always gives the same subset; sorting keeps the file's vertex order.
    """
    if n <= max_points:
        return np.arange(n, dtype=np.int64)
    rng = np.random.default_rng(seed)
    return np.sort(rng.choice(n, size=max_points, replace=False)).astype(np.int64)
