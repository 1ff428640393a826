"""Body shapes the wardrobe dresses: adults of varied sex, age, build and height."""
import numpy as np

# Ranges of Anny phenotypes in [0, 1] that give adults (about 1.50 to 1.95 m, young to old, thin to heavy).
ADULT_RANGES = {
    "gender": (0.0, 1.0),
    "age": (0.6, 0.95),
    "muscle": (0.1, 0.9),
    "weight": (0.05, 0.95),
    "height": (0.2, 0.6),
    "proportions": (0.2, 0.8),
}


def sample_shape(body, rng: np.random.Generator) -> np.ndarray:
    """A shape vector (S,) for `body`: adult phenotypes for Anny; betas ~ N(0, 1) clipped to +-2 for SMPL."""
    if tuple(body.shape_names) == tuple(ADULT_RANGES):
        return np.array([rng.uniform(*ADULT_RANGES[name]) for name in body.shape_names])
    return np.clip(rng.standard_normal(len(body.shape_names)), -2, 2)
