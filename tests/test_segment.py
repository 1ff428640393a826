"""Segmentation of unlabelled scans: pants or skirt, decided by the garment models; bare feet or shoes;
bare forearms."""
import numpy as np
import pytest
import trimesh
from scipy.spatial import cKDTree

from smplicit_fit.body import PART_INDEX
from smplicit_fit.fitting.segment import SHOE_MIN_OFFSET, SKIN_OFFSET, bare_feet, bare_forearms, lower_garment_by_models
from smplicit_fit.fitting.state import FitState
from smplicit_fit.fitting.target import ScanTarget
from smplicit_fit.garment_classes import LABELS
from smplicit_fit.wardrobe import scans

OPTIONS = dict(views=16, ray_spacing=0.008, poisson_depth=7, target_vertices=12000, shoes_probability=0.0,
               hair_probability=0.0, two_layers_probability=0.0)


def _scan(anny_body, seed, skirt):
    made = scans.make_scan(anny_body, np.random.default_rng(seed), scans.ScanOptions(skirt_probability=float(skirt), **OPTIONS))
    normals = trimesh.Trimesh(made.vertices, made.faces, process=False).vertex_normals
    return made, ScanTarget(made.vertices, np.asarray(normals), made.labels, cKDTree(made.vertices))


@pytest.mark.parametrize("seed,skirt", [(5, True), (6, False)])
def test_the_lower_garment_is_the_class_whose_model_explains_it(anny_body, seed, skirt):
    made, target = _scan(anny_body, seed, skirt)
    truth = "skirt" if skirt else "pants"
    wrong = "pants" if skirt else "skirt"
    assert (target.labels == LABELS[truth]).sum() > 500
    state = FitState.start(anny_body, made.body_shape, made.body_pose)
    labels = target.labels.copy()
    labels[labels == LABELS[truth]] = LABELS[wrong]  # a segmentation that guessed the other class
    decided, errors = lower_garment_by_models(anny_body, state, target, labels, np.random.default_rng(0))
    assert set(errors) == {"pants", "skirt"}
    assert errors[truth] < errors[wrong]
    assert np.all(decided[target.labels == LABELS[truth]] == LABELS[truth])
    assert np.all(decided[target.labels == LABELS["upper"]] == LABELS["upper"])


def _feet_labels(offset):
    return np.where(offset < SKIN_OFFSET, LABELS["skin"], LABELS["shoes"]).astype(np.uint8)


def test_bare_feet_fitted_loosely_get_no_shoes():
    """A third of the points of a loosely fitted bare foot lie beyond SKIN_OFFSET: the median decides."""
    rng = np.random.default_rng(0)
    offset = np.concatenate([rng.normal(0.002, 0.008, 900), rng.normal(0.010, 0.004, 100)])  # feet, then shins
    feet = np.arange(len(offset)) < 900
    labels = _feet_labels(offset)
    assert 0.2 < np.mean(labels[feet] == LABELS["shoes"]) < 0.5
    bare, notes = bare_feet(labels, feet, offset)
    assert np.all(bare[feet] == LABELS["skin"]) and len(notes) == 1 and "bare" in notes[0]
    assert np.array_equal(bare[~feet], labels[~feet])  # only the feet change


def test_shoes_stay_shoes():
    rng = np.random.default_rng(1)
    offset = rng.normal(SHOE_MIN_OFFSET + 0.008, 0.006, 800)
    labels = _feet_labels(offset)
    kept, notes = bare_feet(labels, np.ones(len(offset), bool), offset)
    assert np.array_equal(kept, labels) and notes == []


def test_a_forearm_without_sleeve_before_the_garment_fit_stays_bare():
    parts = np.repeat([PART_INDEX["lowerarm_l"], PART_INDEX["lowerarm_r"], PART_INDEX["torso"]], 100)
    before = np.full(300, LABELS["skin"], np.uint8)
    before[100:170] = LABELS["upper"]  # the right forearm is mostly sleeve, the left had 10 stray points
    before[:10] = LABELS["upper"]
    before[200:] = LABELS["upper"]
    after = np.full(300, LABELS["upper"], np.uint8)  # the fitted upper model claimed both forearms
    out = bare_forearms(after, before, parts)
    assert np.all(out[:100] == LABELS["skin"])
    assert np.all(out[100:] == LABELS["upper"])
