"""Random garment codes that give a garment: draws from the truncated latent distribution, checked on the body.

`random_code` draws z from `LatentSpace.sample` (each PCA coordinate within TRUNCATION_SDS standard
deviations) and draws again, from the same generator, while the code's shell would be empty on the given body:
the same generator state gives the same code.
"""
import numpy as np
import torch
from torch.nn.utils import parametrize

from ..errors import InputError
from .extract import extract_mesh
from .generate import extraction_settings, udf_function
from .model import GarmentModel

RANDOM_CODE_TRIES = 8


def shell_faces_at_half_resolution(model: GarmentModel, body, shape: torch.Tensor, z, resolution: int = 256) -> int:
    """Faces of the code's shell extracted at resolution // 2 with the level `garment_mesh` uses at `resolution`:
    a fast test that the extraction at `resolution` is not empty (at 256^3: 0.1-0.16 s, a fifth of `garment_mesh`).

    Both search the same coarse grids, the finer one a level further (`search_levels`: 128 -> (16, 3), 256 ->
    (16, 4)), with the same cells, values and tests; each starts its shell from the grid points inside it. So a
    shell found here is found there. The converse fails now and then (a shell that only the further level's
    points fall in), which costs `random_code` a draw. Extracted at its own, thicker level (0.8 voxel), a
    coarse grid also finds shells where the field never comes as close to zero as the fine level, shells that
    `garment_mesh` gives empty."""
    lo, hi = model.box(body, shape)
    settings = extraction_settings(model, lo, hi, resolution)
    settings["resolution"] = max(1, resolution // 2)
    with parametrize.cached():
        return len(extract_mesh(udf_function(model, body, shape, torch.as_tensor(z)), lo, hi, **settings).faces)


def random_code(model: GarmentModel, body, shape: torch.Tensor, rng: np.random.Generator, resolution: int = 256,
                tries: int = RANDOM_CODE_TRIES) -> np.ndarray:
    """A random code z (Z,) of the model's class whose garment on the shaped body (shape (1, S)) is not empty
    when extracted at `resolution` (`garment_mesh`).

    Drawn from `model.latent.sample(rng)` (the truncated Gaussian of the training codes) up to `tries` times;
    deterministic in the generator's state. Raises InputError where every draw gives an empty shell."""
    if model.latent is None:
        raise InputError(f"the {model.cls} model holds no latent statistics; train it with `smplicit-fit train`")
    if tries < 1:
        raise ValueError(f"tries must be at least 1, got {tries}")
    for _ in range(tries):
        z = model.latent.sample(rng)[0]
        if shell_faces_at_half_resolution(model, body, shape, z, resolution):
            return z
    raise InputError(f"{tries} random {model.cls} codes in a row gave no garment on this body; "
                     "try another --seed, or a --prototype")
