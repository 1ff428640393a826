import json

import numpy as np
import pytest
import torch

from smplicit_fit.errors import InputError
from smplicit_fit.garments.generate import garment_mesh
from smplicit_fit.garments.model import TRUNCATION_SDS, load_garment_model
from smplicit_fit.garments.sampling import random_code, shell_faces_at_half_resolution

# Seeds of `sample CLASS --random --seed S` whose unbounded draw gave no garment at 256^3 (measured on seeds
# 1-100 of every class; none for shoes or hair, whose worst draw, shoes 26, gave a torn shoe).
EMPTY_BEFORE = (("upper", 3), ("upper", 13), ("pants", 26), ("skirt", 84))


@pytest.fixture(scope="module")
def models():
    return {cls: load_garment_model(cls) for cls in ("upper", "pants", "skirt")}


def unbounded_draw(model, seed):
    """`sample --random --seed S` before: one draw from the whole Gaussian."""
    return model.latent.sample(np.random.default_rng(seed), truncation=None)[0]


@pytest.mark.parametrize("cls", ["upper", "shoes"])
def test_random_codes_stay_within_their_support_and_keep_its_spread(cls):
    latent = load_garment_model(cls).latent
    coordinates = latent.standardised(latent.sample(np.random.default_rng(0), 4000))
    assert np.abs(coordinates).max() <= TRUNCATION_SDS + 1e-6
    # Still the fitted distribution: centred, each coordinate with the spread of the truncated normal (0.88).
    assert np.abs(coordinates.mean(0)).max() < 0.07
    assert np.allclose(coordinates.std(0), 0.880, atol=0.04)
    # The whole Gaussian leaves that support on some coordinate in about 1 draw in 2 (1 - 0.954^Z).
    unbounded = latent.standardised(latent.sample(np.random.default_rng(0), 4000, truncation=None))
    assert (np.abs(unbounded) > TRUNCATION_SDS).any(1).mean() > 0.1


def test_the_same_seed_gives_the_same_code(anny_body, models):
    model, shape = models["upper"], anny_body.default_shape()
    first = random_code(model, anny_body, shape, np.random.default_rng(7), resolution=64)
    assert np.array_equal(first, random_code(model, anny_body, shape, np.random.default_rng(7), resolution=64))
    assert not np.allclose(first, random_code(model, anny_body, shape, np.random.default_rng(8), resolution=64))
    assert np.array_equal(model.latent.sample(np.random.default_rng(7)), model.latent.sample(np.random.default_rng(7)))


@pytest.mark.parametrize("cls,seed", EMPTY_BEFORE)
def test_seeds_that_gave_no_garment_now_give_one(anny_body, models, cls, seed):
    model, shape = models[cls], anny_body.default_shape()
    assert shell_faces_at_half_resolution(model, anny_body, shape, unbounded_draw(model, seed)) == 0
    z = random_code(model, anny_body, shape, np.random.default_rng(seed))
    mesh = garment_mesh(model, anny_body, shape, torch.as_tensor(z), resolution=256, tighten=False)
    assert len(mesh.faces) > 20000


def test_an_empty_draw_is_drawn_again_from_the_same_generator(anny_body, models, monkeypatch):
    """With the unbounded sampler (seed 3: its first draw empty) the check alone still gives a garment: the
    second draw of that generator."""
    model, shape = models["upper"], anny_body.default_shape()
    bounded = model.latent.sample
    monkeypatch.setattr(model.latent, "sample", lambda rng: bounded(rng, truncation=None))
    z = random_code(model, anny_body, shape, np.random.default_rng(3))
    rng = np.random.default_rng(3)
    first, second = model.latent.sample(rng)[0], model.latent.sample(rng)[0]
    assert shell_faces_at_half_resolution(model, anny_body, shape, first) == 0
    assert np.array_equal(z, second)


def test_codes_that_never_give_a_garment_are_refused_in_one_line(anny_body, models, monkeypatch):
    model, draws = models["pants"], []
    empty = unbounded_draw(model, 26)

    def always_empty(rng):
        draws.append(rng.standard_normal())
        return empty[None]

    monkeypatch.setattr(model.latent, "sample", always_empty)
    with pytest.raises(InputError, match="^3 random pants codes in a row gave no garment on this body; try another"):
        random_code(model, anny_body, anny_body.default_shape(), np.random.default_rng(0), tries=3)
    assert len(draws) == 3 and len(set(draws)) == 3  # three draws, each from where the one before left the rng


@pytest.mark.parametrize("seed,faces", [(55, 0), (62, 70000)])
def test_the_fast_check_agrees_with_the_extraction_where_a_coarse_one_does_not(anny_body, models, seed, faces):
    """Upper 55 has a shell at 64^3 at that grid's own level, none at 256^3; 62 has one at 256^3 that 64^3 at
    256^3's level misses. Half the resolution at the full one's level gets both right."""
    model, shape = models["upper"], anny_body.default_shape()
    z = unbounded_draw(model, seed)
    full = len(garment_mesh(model, anny_body, shape, torch.as_tensor(z), resolution=256, tighten=False).faces)
    assert (full == 0) == (faces == 0) and full >= faces
    assert (shell_faces_at_half_resolution(model, anny_body, shape, z, 256) > 0) == (full > 0)


def test_sample_random_seed_3_writes_a_garment(tmp_path):
    from smplicit_fit.cli.main import main

    out = tmp_path / "upper"
    assert main(["sample", "upper", "--random", "--seed", "3", "--out", str(out), "--quiet"]) == 0
    with open(out / "garment.json") as handle:
        assert json.load(handle)["faces"] > 20000
